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
  const auto samples = ExtractLaserLine(picture, PixelFormat::kMono8);
  ASSERT_EQ(samples.size(), 100u);
  for (const LineSample& s : samples) {
    EXPECT_NEAR(s.u_px, center(s.row), 0.05) << "row " << s.row;
    EXPECT_NEAR(s.width_px, 1.2, 0.3);
    EXPECT_GT(s.quality, 0.9f);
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
