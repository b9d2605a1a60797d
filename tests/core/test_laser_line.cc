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

// A line given by its normal distance: a Gaussian of `sigma_px` across the curve, where
// `distance(u, v)` is the signed distance of the pixel centre to the curve (a point sample of
// the profile; the pixel integration of a slanted line is not separable).
template <typename Distance>
Image8 RidgePicture(int width, int height, Distance distance, double sigma_px, double peak_dn, double background_dn) {
  Image8 image(width, height, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double d = distance(u, v);
      image.row(v)[u] = std::uint8_t(std::lround(std::min(255.0, background_dn + peak_dn * std::exp(-0.5 * d * d / (sigma_px * sigma_px)))));
    }
  return image;
}

// Steger's detector on a line slanted 50 degrees from the columns: its row profile is
// 1 / cos 50 = 1.56 times wider than its normal one; the centre where it crosses each row and
// the row width must come out right.
TEST(LaserLine, StegerFindsTheCentresOfASlantedLine) {
  const double angle = 50 * M_PI / 180, u0 = 100;
  const auto distance = [&](int u, int v) { return (u - u0 - std::tan(angle) * v) * std::cos(angle); };
  const Image8 picture = RidgePicture(400, 120, distance, 1.5, 180, 6);
  LaserLineOptions steger;
  steger.method = LineMethod::kSteger;
  const auto samples = ExtractLaserLine(picture, PixelFormat::kMono8, steger);
  ASSERT_EQ(samples.size(), 120u - 2 * 3);  // 3 sigma rows at the top and bottom have none
  for (const LineSample& s : samples) {
    EXPECT_NEAR(s.u_px, u0 + std::tan(angle) * s.row, 0.03) << "row " << s.row;
    // The width reads about 10 % low here: the row background (rule 4) is taken 6 px from the
    // peak, still on this wide row profile's flank.
    EXPECT_NEAR(s.width_px, 1.5 / std::cos(angle), 0.3) << "row " << s.row;
  }
}

// A curved line (an arc of radius 150 px), the case Steger's detector is for: every row's
// crossing within 0.05 px.
TEST(LaserLine, StegerFollowsACurvedLine) {
  const double cu = -20, cv = 60, radius = 150;
  const auto distance = [&](int u, int v) { return std::hypot(u - cu, v - cv) - radius; };
  const Image8 picture = RidgePicture(300, 120, distance, 1.2, 200, 5);
  LaserLineOptions steger;
  steger.method = LineMethod::kSteger;
  const auto samples = ExtractLaserLine(picture, PixelFormat::kMono8, steger);
  ASSERT_EQ(samples.size(), 120u - 2 * 3);
  for (const LineSample& s : samples) {
    const double exact = cu + std::sqrt(radius * radius - (s.row - cv) * (s.row - cv));
    EXPECT_NEAR(s.u_px, exact, 0.05) << "row " << s.row;
  }
}

// On the red sites of a Bayer mosaic, with noise-free 8-bit pixel-integrated lines swept over
// two site periods (as GaussianFitHasNoPixelLockingOnBayerRedSites): Steger's S-curve comes
// from the sampled line's alias, which a wider smoothing takes away (laser_line.h): at 2 site
// spacings it is within 0.03 px peak to peak, at the default 1 it is larger.
TEST(LaserLine, StegerPixelLockingFallsWithItsSmoothing) {
  const int rows = 200;
  const auto center = [](int v) { return 300.0 + 2.0 * v / rows; };
  const Image8 picture = LinePicture(640, rows, center, 1.2, 200, 4);
  const auto s_curve = [&](double sigma_sites) {
    LaserLineOptions steger;
    steger.method = LineMethod::kSteger;
    steger.steger_sigma_sites = sigma_sites;
    const auto samples = ExtractLaserLine(picture, PixelFormat::kBayerRG8, steger);
    // 3 sigma red rows (6 sigma px) at the top and bottom have none.
    EXPECT_GE(samples.size(), std::size_t(rows - 2 * 6 * sigma_sites - 1));
    double lo = 1e9, hi = -1e9;
    for (const LineSample& s : samples) {
      if (s.row % 2) continue;  // the red rows: measured, not interpolated
      const double e = s.u_px - center(s.row);
      lo = std::min(lo, e), hi = std::max(hi, e);
    }
    return hi - lo;
  };
  const double at_default = s_curve(1.0), at_two = s_curve(2.0);
  EXPECT_LT(at_two, 0.03);
  EXPECT_GT(at_default, at_two);
}

TEST(LaserLine, MethodsAreNamedForTheCommandLine) {
  for (LineMethod m : {LineMethod::kGaussianFit, LineMethod::kCenterOfGravity, LineMethod::kSteger})
    EXPECT_EQ(LineMethodFromName(LineMethodName(m)), m);
  try {
    LineMethodFromName("hessian");
    ADD_FAILURE() << "an unknown name was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steger"), std::string::npos) << e.what();
  }
  LaserLineOptions bad;
  bad.steger_sigma_sites = 0.1;
  EXPECT_NE(bad.Validate().find("steger_sigma_sites"), std::string::npos);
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
