#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {
namespace {

// A picture with a vertical Gaussian line at column center_px(row), pixel-integrated like a
// real sensor, on a flat background, quantized to 8 bits.
template <typename CenterOfRow>
Image8 LinePicture(int width, int height, CenterOfRow center_px, double sigma_px, double peak_dn, double background_dn) {
  Image8 image(width, height, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double k = 1.0 / (std::sqrt(2.0) * sigma_px);
      const double c = center_px(v);
      const double integrated = std::sqrt(M_PI / 2) * sigma_px * (std::erf((u + 0.5 - c) * k) - std::erf((u - 0.5 - c) * k));
      image.row(v)[u] = std::uint8_t(std::lround(std::min(255.0, background_dn + peak_dn * integrated)));
    }
  return image;
}

TEST(LaserLine, CentreOfGravityFindsSubPixelCentresOnMono) {
  const auto center = [](int v) { return 200.0 + 0.173 * v; };  // a slanted line
  const Image8 picture = LinePicture(512, 100, center, 1.2, 180, 6);
  LaserLineOptions cog;
  cog.method = LineMethod::kCenterOfGravity;
  const auto samples = ExtractLaserLine(picture, PixelFormat::kMono8, cog);
  ASSERT_EQ(samples.size(), 100u);
  for (const LineSample& s : samples) {
    EXPECT_NEAR(s.u_px, center(s.row), 0.05) << "row " << s.row;
    EXPECT_NEAR(s.width_px, 1.2, 0.3);
    EXPECT_GT(s.quality, 0.9f);
  }
}

TEST(LaserLine, GaussianFitFindsSubPixelCentresOnMono) {
  const auto center = [](int v) { return 200.0 + 0.173 * v; };
  const Image8 picture = LinePicture(512, 100, center, 1.0, 180, 6);
  const auto samples = ExtractLaserLine(picture, PixelFormat::kMono8);  // the default method
  ASSERT_EQ(samples.size(), 100u);
  for (const LineSample& s : samples) {
    EXPECT_NEAR(s.u_px, center(s.row), 0.02) << "row " << s.row;
    EXPECT_NEAR(s.width_px, 1.0, 0.15);
  }
}

// The pixel-locking S-curve: the error as a function of the line's sub-pixel phase against
// the red sites (period 2 px on a Bayer mosaic), for a narrow line (sigma 1 px), noise-free
// but 8-bit. The Gaussian fit must keep it within 0.02 px peak to peak; the centre of
// gravity, for comparison, shows it (this is why it is not the default).
TEST(LaserLine, GaussianFitHasNoPixelLockingOnBayerRedSites) {
  const int rows = 200;
  const auto center = [](int v) { return 300.0 + 2.0 * v / rows; };  // two red-site periods
  const Image8 picture = LinePicture(640, rows, center, 1.0, 200, 4);
  double lo = 1e9, hi = -1e9, cog_lo = 1e9, cog_hi = -1e9;
  const auto samples = ExtractLaserLine(picture, PixelFormat::kBayerRG8);
  LaserLineOptions cog;
  cog.method = LineMethod::kCenterOfGravity;
  const auto cog_samples = ExtractLaserLine(picture, PixelFormat::kBayerRG8, cog);
  ASSERT_EQ(samples.size(), std::size_t(rows));
  ASSERT_EQ(cog_samples.size(), std::size_t(rows));
  for (std::size_t i = 0; i < samples.size(); i += 2) {  // the even rows: measured, not interpolated
    const double e = samples[i].u_px - center(samples[i].row), c = cog_samples[i].u_px - center(samples[i].row);
    lo = std::min(lo, e), hi = std::max(hi, e);
    cog_lo = std::min(cog_lo, c), cog_hi = std::max(cog_hi, c);
  }
  EXPECT_LT(hi - lo, 0.02);
  EXPECT_GT(cog_hi - cog_lo, 0.03);
}

TEST(LaserLine, RegionOfInterestLimitsTheSearch) {
  const Image8 picture = LinePicture(256, 40, [](int) { return 100.3; }, 1.0, 150, 5);
  LaserLineOptions options;
  options.roi = {50, 10, 100, 20};
  const auto inside = ExtractLaserLine(picture, PixelFormat::kMono8, options);
  ASSERT_EQ(inside.size(), 20u);
  EXPECT_EQ(inside.front().row, 10);
  EXPECT_EQ(inside.back().row, 29);
  options.roi = {150, 0, 100, 0};  // the line lies left of the region
  EXPECT_TRUE(ExtractLaserLine(picture, PixelFormat::kMono8, options).empty());
  options.roi = {200, 0, 100, 0};  // leaves the picture
  EXPECT_THROW(ExtractLaserLine(picture, PixelFormat::kMono8, options), InputError);
}

TEST(LaserLine, AmbientSubtractionRemovesAFixedBrightPattern) {
  // A lamp's reflection brighter than the laser: without the laser-off picture every row is
  // ambiguous or wrong; with it the line is found where it is.
  Image8 ambient = LinePicture(256, 16, [](int) { return 40.0; }, 3.0, 230, 10);
  Image8 picture = ambient;
  const Image8 laser = LinePicture(256, 16, [](int) { return 150.6; }, 1.0, 120, 0);
  for (std::size_t i = 0; i < picture.pixels.size(); ++i)
    picture.pixels[i] = std::uint8_t(std::min(255, picture.pixels[i] + laser.pixels[i]));
  for (const LineSample& s : ExtractLaserLine(picture, PixelFormat::kMono8)) EXPECT_GT(std::abs(s.u_px - 150.6), 1.0);
  const auto samples = ExtractLaserLine(picture, ambient, PixelFormat::kMono8);
  ASSERT_EQ(samples.size(), 16u);
  for (const LineSample& s : samples) EXPECT_NEAR(s.u_px, 150.6, 0.05);
  EXPECT_THROW(ExtractLaserLine(picture, Image8(128, 16, 1), PixelFormat::kMono8), InputError);
}

TEST(LaserLine, HorizontalLinesAreSearchedColumnByColumn) {
  const auto center = [](int v) { return 60.0 + 0.21 * v; };
  const Image8 vertical = LinePicture(160, 120, center, 1.3, 170, 5);
  Image8 horizontal(120, 160, 1);  // the same line turned: it runs along the rows
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) horizontal.row(u)[v] = vertical.row(v)[u];
  LaserLineOptions options;
  options.orientation = LineOrientation::kHorizontal;
  const auto samples = ExtractLaserLine(horizontal, PixelFormat::kBayerRG8, options);
  ASSERT_EQ(samples.size(), 120u);
  for (const LineSample& s : samples) {
    double u = 0, v = 0;
    SamplePixel(s, options.orientation, &u, &v);
    EXPECT_EQ(u, s.row);                             // the column searched
    // The line's sub-pixel row there; the last (odd) column copies the one before it.
    EXPECT_NEAR(v, center(std::min(s.row, 118)), 0.05) << s.row;
  }
}

TEST(LaserLine, BayerUsesRedSitesAndGivesEveryRow) {
  // A red laser on an RG8 mosaic: red sites see it fully, green and blue sites barely.
  const auto center = [](int v) { return 300.4 + 0.05 * v; };
  Image8 picture = LinePicture(640, 64, center, 1.1, 200, 4);
  for (int v = 0; v < picture.height; ++v)
    for (int u = 0; u < picture.width; ++u)
      if (v % 2 || u % 2) picture.row(v)[u] = std::uint8_t(4 + (picture.row(v)[u] - 4) / 12);
  const auto samples = ExtractLaserLine(picture, PixelFormat::kBayerRG8);
  // Every row, odd rows from the red rows above and below (the last one from the row above).
  ASSERT_EQ(samples.size(), 64u);
  for (const LineSample& s : samples) EXPECT_NEAR(s.u_px, center(s.row), 0.1) << "row " << s.row;
}

TEST(LaserLine, RowsWithoutALineGiveNothing) {
  const Image8 dark = LinePicture(256, 32, [](int) { return 100.0; }, 1.0, 3, 5);  // 3 DN: below threshold
  EXPECT_TRUE(ExtractLaserLine(dark, PixelFormat::kMono8).empty());
}

TEST(LaserLine, ASecondStrongPeakMakesTheRowAmbiguousAndDropped) {
  Image8 picture = LinePicture(256, 8, [](int) { return 80.0; }, 1.0, 150, 5);
  const Image8 reflection = LinePicture(256, 8, [](int) { return 180.0; }, 1.0, 120, 0);
  for (std::size_t i = 0; i < picture.pixels.size(); ++i)
    picture.pixels[i] = std::uint8_t(std::min(255, picture.pixels[i] + reflection.pixels[i]));
  EXPECT_TRUE(ExtractLaserLine(picture, PixelFormat::kMono8).empty());
  LaserLineOptions lenient;
  lenient.max_second_peak_ratio = 1.0;
  EXPECT_EQ(ExtractLaserLine(picture, PixelFormat::kMono8, lenient).size(), 8u);
}

TEST(LaserLine, SaturatedLinesAreDropped) {
  const Image8 picture = LinePicture(256, 4, [](int) { return 100.0; }, 2.0, 2000, 5);
  EXPECT_TRUE(ExtractLaserLine(picture, PixelFormat::kMono8).empty());
}

TEST(LaserLine, InvalidOptionsAndPicturesAreRefusedWithTheReason) {
  const Image8 picture(64, 4, 1);
  LaserLineOptions bad;
  bad.window_half_width_px = 1;
  EXPECT_THROW(ExtractLaserLine(picture, PixelFormat::kMono8, bad), InputError);
  try {
    ExtractLaserLine(picture, PixelFormat::kMono8, bad);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("window_half_width_px"), std::string::npos);
  }
  EXPECT_THROW(ExtractLaserLine(Image8(63, 4, 1), PixelFormat::kBayerRG8), InputError);
}

}  // namespace
}  // namespace colorscan::core
