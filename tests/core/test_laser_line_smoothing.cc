// Rule 9 of laser_line.h: the centres averaged along the line (core/laserline/line_smoothing.h).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/common/errors.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {
namespace {

// A vertical Gaussian line at column center_px(row), pixel-integrated, times a per-pixel
// factor (speckle) from `gain(u, v)`, on a flat background, quantized to 8 bits. Rows where
// center_px is NaN have no line.
template <typename CenterOfRow, typename Gain>
Image8 SpeckledLine(int width, int height, CenterOfRow center_px, Gain gain, double sigma_px, double peak_dn) {
  const double background_dn = 4, k = 1.0 / (std::sqrt(2.0) * sigma_px);
  Image8 image(width, height, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double c = center_px(v);
      const double integrated =
          std::isnan(c) ? 0 : std::sqrt(M_PI / 2) * sigma_px * (std::erf((u + 0.5 - c) * k) - std::erf((u - 0.5 - c) * k));
      image.row(v)[u] = std::uint8_t(std::lround(std::min(255.0, background_dn + peak_dn * integrated * gain(u, v))));
    }
  return image;
}

const auto kNoSpeckle = [](int, int) { return 1.0; };

// The row a sample's centre was measured on: on Bayer the last row, odd, copies the row above
// (laser_line.h, rule 1).
int MeasuredRow(const LineSample& s, PixelFormat format, int height) {
  return format == PixelFormat::kBayerRG8 && s.row == height - 1 ? s.row - 1 : s.row;
}

double RmsError(const std::vector<LineSample>& samples, const std::function<double(int)>& center) {
  double sum = 0;
  for (const LineSample& s : samples) sum += (s.u_px - center(s.row)) * (s.u_px - center(s.row));
  return std::sqrt(sum / std::max<std::size_t>(1, samples.size()));
}

// The window is symmetric and its fit quadratic: a slanted straight line and an arc of radius
// 150 px keep their centres (noise-free, 8-bit) as without the smoothing, on mono and Bayer.
TEST(LaserLineSmoothing, KeepsStraightAndCurvedLinesWhereTheyAre) {
  const auto slanted = [](int v) { return 200.0 + 0.3 * v; };
  const auto arc = [](int v) { return 100.0 + std::sqrt(150.0 * 150.0 - (v - 60.0) * (v - 60.0)); };
  for (PixelFormat format : {PixelFormat::kMono8, PixelFormat::kBayerRG8}) {
    for (const std::function<double(int)>& center : {std::function<double(int)>(slanted), std::function<double(int)>(arc)}) {
      const Image8 picture = SpeckledLine(400, 120, center, kNoSpeckle, 1.3, 190);
      const auto samples = ExtractLaserLine(picture, format);
      ASSERT_EQ(samples.size(), 120u);
      for (const LineSample& s : samples) EXPECT_NEAR(s.u_px, center(MeasuredRow(s, format, 120)), 0.04) << "row " << s.row;
    }
  }
}

// Speckle-like scatter (an independent gain per pixel, contrast 0.4) moves each row's centre
// independently; averaging along the line must cut the RMS error against the true centre by
// at least 1.2x on the red sites of a Bayer mosaic (a parabola through 5 site rows: 1.43x for
// independent rows).
TEST(LaserLineSmoothing, CutsRowToRowScatterUnderSpeckle) {
  std::mt19937 rng(7);
  std::gamma_distribution<double> grains(6.25, 1 / 6.25);  // mean 1, contrast 1 / sqrt(6.25)
  std::vector<double> gain(640 * 400);
  for (double& g : gain) g = grains(rng);
  const auto speckle = [&](int u, int v) { return gain[std::size_t(v) * 640 + u]; };
  const auto center = [](int v) { return 300.0 + 0.21 * v; };
  const Image8 picture = SpeckledLine(640, 400, center, speckle, 1.3, 170);
  LaserLineOptions per_row;
  per_row.along_line_half_px = 0;
  const auto raw = ExtractLaserLine(picture, PixelFormat::kBayerRG8, per_row);
  const auto smoothed = ExtractLaserLine(picture, PixelFormat::kBayerRG8);
  ASSERT_GT(raw.size(), 360u);
  ASSERT_GT(smoothed.size(), 360u);
  const double raw_rms = RmsError(raw, center), smoothed_rms = RmsError(smoothed, center);
  std::printf("per row %.4f px, along the line %.4f px (%.2fx)\n", raw_rms, smoothed_rms, raw_rms / smoothed_rms);
  EXPECT_GT(raw_rms, 0.05);  // the speckle was really there
  EXPECT_LT(smoothed_rms * 1.2, raw_rms);
}

// A depth jump (the line steps 4 px at row 60, more than max_row_jump_px) and a gap (rows
// 90-95 dark): every row keeps its own surface's centre, none is pulled towards the other.
TEST(LaserLineSmoothing, NeverAveragesAcrossADepthJumpOrAGap) {
  const auto center = [](int v) {
    if (v >= 90 && v < 96) return std::nan("");
    return v < 60 ? 200.0 + 0.1 * v : 204.0 + 0.1 * v;
  };
  for (PixelFormat format : {PixelFormat::kMono8, PixelFormat::kBayerRG8}) {
    const auto samples = ExtractLaserLine(SpeckledLine(400, 120, center, kNoSpeckle, 1.3, 190), format);
    ASSERT_GT(samples.size(), 100u);
    for (const LineSample& s : samples) {
      ASSERT_FALSE(std::isnan(center(s.row))) << "row " << s.row;
      EXPECT_NEAR(s.u_px, center(MeasuredRow(s, format, 120)), 0.04) << "row " << s.row;
    }
  }
}

TEST(LaserLineSmoothing, AnOutOfRangeWindowIsRefusedByName) {
  LaserLineOptions bad;
  bad.along_line_half_px = 17;
  try {
    ExtractLaserLine(Image8(64, 4, 1), PixelFormat::kMono8, bad);
    FAIL() << "accepted along_line_half_px 17";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("along_line_half_px"), std::string::npos);
  }
}

}  // namespace
}  // namespace colorscan::core
