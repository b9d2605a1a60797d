#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/common/errors.h"
#include "core/image/bayer.h"
#include "core/laserline/laser_albedo.h"
#include "core/laserline/laser_line.h"
#include "core/laserline/laser_line_reference.h"

namespace colorscan::core {
namespace {

constexpr double kBlackDn = 4;

// A camera whose red channel sees only red, black at 4 DN and white at 224 DN.
ColorResponse Response() {
  ColorResponse response;
  response.black_dn = kBlackDn;
  response.white_dn = Eigen::Vector3d::Constant(224);
  return response;
}

// The red reflectance of a painted surface whose paint changes at column `border` over about
// 1.5 px: 0.6 on the left, 0.15 on the right.
double Reflectance(double u, double border) { return 0.15 + 0.45 / (1 + std::exp((u - border) / 0.4)); }

std::uint8_t Dn(double value) { return std::uint8_t(std::clamp(std::lround(value), 0L, 255L)); }

// A Bayer picture of the surface under uniform light (laser off), white at 220 DN above black.
Image8 ColorPictureOf(int width, int height, double border) {
  Image8 image(width, height, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) image.row(v)[u] = Dn(kBlackDn + 220 * Reflectance(u, border));
  return image;
}

// Its laser picture: a Gaussian line of `sigma` px at column `center` (the same in every row),
// times the reflectance, peaking at 240 DN on white.
Image8 LaserPictureOf(int width, int height, double center, double sigma, double border) {
  Image8 image(width, height, 1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double d = (u - center) / sigma;
      image.row(v)[u] = Dn(kBlackDn + 240 * std::exp(-0.5 * d * d) * Reflectance(u, border));
    }
  return image;
}

// A line of sigma 1.2 px whose centre lies 0.8 px left of a paint border: without the color
// picture the brighter left side pulls the centre by more than 0.2 px; divided by it, every row
// is within 0.02 px (8-bit rounding) of the true centre, at eight phases against the red sites.
TEST(LaserAlbedo, DividingByTheColorPictureRemovesAPaintBordersPull) {
  for (int k = 0; k < 8; ++k) {
    const double center = 40 + 0.25 * k, border = center + 0.8;
    const Image8 color = ColorPictureOf(80, 8, border), laser = LaserPictureOf(80, 8, center, 1.2, border);
    const LaserAlbedo albedo(ToRgb(color, PixelFormat::kBayerRG8), PixelFormat::kBayerRG8, Response());
    const std::vector<LineSample> raw = ExtractLaserLine(laser, PixelFormat::kBayerRG8);
    const std::vector<LineSample> divided = ExtractLaserLine(laser, albedo, PixelFormat::kBayerRG8);
    ASSERT_EQ(raw.size(), 8u) << "phase " << k;
    ASSERT_EQ(divided.size(), 8u) << "phase " << k;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      EXPECT_LT(raw[i].u_px - center, -0.2) << "phase " << k << " row " << raw[i].row;
      EXPECT_NEAR(divided[i].u_px, center, 0.02) << "phase " << k << " row " << divided[i].row;
    }
  }
}

// The reflectance at the laser's sites: the color picture's red above black, corrected by the
// color matrix (the camera's red also sees some green), read at the position the filter's
// shift gives; unknown (0) where it is too dark or clipped, none for a grey (Mono8) camera.
TEST(LaserAlbedo, ReadsTheCorrectedRedAboveBlackAndRefusesDarkAndClippedOnes) {
  Image8 rgb(8, 4, 3);
  for (int u = 0; u < 8; ++u) {
    rgb.row(0)[3 * u] = std::uint8_t(20 + 10 * u);  // red 20, 30, ... 90 along row 0
    rgb.row(0)[3 * u + 1] = 64;                      // and some green
    rgb.row(2)[3 * u] = 255;                         // row 2 clipped
  }
  rgb.row(0)[0] = 10;  // 6 DN above black: too dark
  ColorResponse response = Response();
  const LaserAlbedo plain(rgb, PixelFormat::kBayerRG8, response);
  EXPECT_FLOAT_EQ(plain.Row(0)[2], 40 - 4);  // the red site (2, 0)
  EXPECT_FLOAT_EQ(plain.Row(0)[0], 0);        // too dark
  EXPECT_FLOAT_EQ(plain.Row(0)[1], 0);        // a green site is no laser site
  EXPECT_FLOAT_EQ(plain.Row(2)[4], 0);        // clipped
  // A red channel that sees a tenth of the green: the matrix takes it out again.
  response.ccm << 1, -0.1, 0, 0, 1, 0, 0, 0, 1;
  const LaserAlbedo corrected(rgb, PixelFormat::kBayerRG8, response);
  EXPECT_NEAR(corrected.Row(0)[2], (40 - 4) - 0.1 * (64 - 4), 1e-4);
  // Shifted by (1, 0) px: the laser site at column 4 sees column 3 of the color picture.
  const LaserAlbedo shifted(rgb, PixelFormat::kBayerRG8, Response(), 1.0, 0.0);
  EXPECT_FLOAT_EQ(shifted.Row(0)[4], 50 - 4);
  const LaserAlbedo half(rgb, PixelFormat::kBayerRG8, Response(), 0.5, 0.0);
  EXPECT_FLOAT_EQ(half.Row(0)[4], 0.5f * (50 + 60) - 4);
  EXPECT_TRUE(LaserAlbedo(rgb, PixelFormat::kMono8, Response()).empty());
  EXPECT_THROW(LaserAlbedo(Image8(8, 4, 1), PixelFormat::kBayerRG8, Response()), InputError);
  // A reflectance of another size than the laser picture is refused.
  EXPECT_THROW(ExtractLaserLine(Image8(10, 4, 1), plain, PixelFormat::kBayerRG8), InputError);
}

// The fast path against the plain reference with rule 10: the same rows and centres on random
// painted pictures, both formats that carry a red channel, both per-row methods.
TEST(LaserAlbedo, FastPathMatchesTheReferenceOnRandomPaint) {
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::size_t rows_found = 0;
  for (int picture = 0; picture < 200; ++picture) {
    const bool bayer = picture % 2 == 0;
    const int width = 2 * (30 + int(rng() % 100)), height = 2 * (2 + int(rng() % 6)), channels = bayer ? 1 : 3;
    const double center = 12 + uniform(rng) * (width - 24), border = center + (uniform(rng) - 0.5) * 6;
    const double sigma = 0.7 + 2 * uniform(rng);
    Image8 color(width, height, channels), laser(width, height, channels);
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        const double d = (u - center - 0.2 * v) / sigma, r = Reflectance(u + 0.3 * v, border);
        for (int c = 0; c < channels; ++c) {
          color.row(v)[u * channels + c] = Dn(kBlackDn + 220 * r + 5 * uniform(rng));
          laser.row(v)[u * channels + c] = Dn(kBlackDn + 230 * std::exp(-0.5 * d * d) * r + 2 * uniform(rng));
        }
      }
    const PixelFormat format = bayer ? PixelFormat::kBayerRG8 : PixelFormat::kRgb8;
    const LaserAlbedo albedo(bayer ? ToRgb(color, format) : color, format, Response());
    LaserLineOptions options;
    options.method = picture % 4 < 2 ? LineMethod::kGaussianFit : LineMethod::kCenterOfGravity;
    if (picture % 5 == 0) options.orientation = LineOrientation::kHorizontal;
    const auto fast = ExtractLaserLine(laser, albedo, format, options);
    const auto reference = ExtractLaserLineReference(laser, albedo, format, options);
    ASSERT_EQ(fast.size(), reference.size()) << "picture " << picture;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].row, reference[i].row) << "picture " << picture;
      EXPECT_NEAR(fast[i].u_px, reference[i].u_px, 1e-4) << "picture " << picture << " row " << fast[i].row;
      EXPECT_NEAR(fast[i].width_px, reference[i].width_px, 1e-4) << "picture " << picture;
    }
    rows_found += fast.size();
  }
  EXPECT_GT(rows_found, 300u);  // real lines were compared
}

}  // namespace
}  // namespace colorscan::core
