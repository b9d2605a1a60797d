#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.h"
#include "core/laserline/laser_exposure.h"

namespace colorscan::core {
namespace {

// A linear sensor: black 4 DN + gain(row) * exposure * (pixel-integrated Gaussian line of sigma
// 1.2 px at column 200.3), clipped at 255. gain is in DN per us at the line's centre.
template <typename Gain>
Image8 LinearSensorPicture(double exposure_us, Gain gain) {
  Image8 image(400, 100, 1);
  const double sigma = 1.2, center = 200.3, k = 1.0 / (std::sqrt(2.0) * sigma);
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u) {
      const double profile = std::sqrt(M_PI / 2) * sigma * (std::erf((u + 0.5 - center) * k) - std::erf((u - 0.5 - center) * k));
      image.row(v)[u] = std::uint8_t(std::lround(std::min(255.0, 4 + gain(v) * exposure_us * profile)));
    }
  return image;
}

double PeakOf(const Image8& picture) {
  double peak = 0;
  for (std::uint8_t p : picture.pixels) peak = std::max(peak, double(p));
  return peak;
}

TEST(LaserExposure, AutoExposureBringsThePeaksToTheTarget) {
  const auto gain = [](int) { return 0.05; };
  // Too dark (about 40 DN), then too bright (saturated): each converges to 180 DN above black.
  for (double start_us : {800.0, 40000.0}) {
    double exposure_us = start_us;
    for (int i = 0; i < 4; ++i) exposure_us = NextLaserExposureUs(LinearSensorPicture(exposure_us, gain), PixelFormat::kMono8, exposure_us);
    EXPECT_NEAR(PeakOf(LinearSensorPicture(exposure_us, gain)) - 4, 180, 4) << "from " << start_us << " us";
  }
}

TEST(LaserExposure, SaturatedPicturesCutTheExposureAndEmptyOnesDoubleIt) {
  const auto gain = [](int) { return 0.05; };
  EXPECT_LE(NextLaserExposureUs(LinearSensorPicture(1e5, gain), PixelFormat::kMono8, 1e5), 0.5e5);
  EXPECT_DOUBLE_EQ(NextLaserExposureUs(Image8(400, 100, 1), PixelFormat::kMono8, 1000), 2000);
  LaserExposureOptions bad;
  bad.percentile = 2;
  EXPECT_THROW(NextLaserExposureUs(Image8(400, 100, 1), PixelFormat::kMono8, 1000, bad), InputError);
}

// A surface dark in its upper half (2 % of the light) and bright in the lower: no single
// exposure finds every row (the short one misses the dark rows, the long one saturates the
// bright ones), the merge of both does, each row to the accuracy of a well-exposed line.
TEST(LaserExposure, MergedExposuresFindRowsNoSingleExposureFinds) {
  const auto gain = [](int v) { return v < 50 ? 0.001 : 0.05; };
  const std::vector<double> exposures_us = {4000, 200000};
  std::vector<std::vector<LineSample>> lines;
  LaserLineOptions options;
  options.max_saturated_samples = 0;
  for (double e : exposures_us) lines.push_back(ExtractLaserLine(LinearSensorPicture(e, gain), PixelFormat::kMono8, options));
  EXPECT_LT(lines[0].size(), 100u);
  EXPECT_LT(lines[1].size(), 100u);
  const std::vector<LineSample> merged = MergeExposures(lines, exposures_us);
  ASSERT_EQ(merged.size(), 100u);
  for (std::size_t i = 0; i < merged.size(); ++i) {
    EXPECT_EQ(merged[i].row, int(i));
    EXPECT_NEAR(merged[i].u_px, 200.3, 0.03) << "row " << i;
  }
  EXPECT_THROW(MergeExposures(lines, {1000}), InputError);
}

}  // namespace
}  // namespace colorscan::core
