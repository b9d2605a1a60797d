#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/laserline/laser_line.h"
#include "core/laserline/laser_line_reference.h"

namespace colorscan::core {
namespace {

// A random laser picture: a line of random width, slant and height (sometimes saturating),
// sometimes a second line (a reflection), a random background, noise, 8-bit.
Image8 RandomPicture(std::mt19937& rng, int width, int height, int channels) {
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> noise(0, 1);
  const double u0 = 20 + uniform(rng) * (width - 40), slope = (uniform(rng) - 0.5) * 0.6;
  const double sigma = 0.6 + uniform(rng) * 2.5, peak = 5 + uniform(rng) * 300;
  const bool second = uniform(rng) < 0.3;
  const double u1 = 10 + uniform(rng) * (width - 20), peak1 = uniform(rng) * 200;
  const double background = uniform(rng) * 20, noise_dn = uniform(rng) * 3;
  Image8 image(width, height, channels);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const double d = u - (u0 + slope * v);
      double value = background + peak * std::exp(-0.5 * d * d / (sigma * sigma));
      if (second) value += peak1 * std::exp(-0.5 * (u - u1) * (u - u1) / (sigma * sigma));
      value += noise_dn * noise(rng);
      for (int c = 0; c < channels; ++c)
        image.row(v)[u * channels + c] = std::uint8_t(std::clamp(std::lround(value * (c ? 0.3 : 1.0)), 0L, 255L));
    }
  return image;
}

void ExpectSame(const std::vector<LineSample>& fast, const std::vector<LineSample>& reference, int picture) {
  ASSERT_EQ(fast.size(), reference.size()) << "picture " << picture;
  for (std::size_t i = 0; i < fast.size(); ++i) {
    EXPECT_EQ(fast[i].row, reference[i].row) << "picture " << picture;
    EXPECT_NEAR(fast[i].u_px, reference[i].u_px, 1e-4) << "picture " << picture << " row " << fast[i].row;
    EXPECT_NEAR(fast[i].width_px, reference[i].width_px, 1e-4) << "picture " << picture;
    EXPECT_NEAR(fast[i].peak_dn, reference[i].peak_dn, 1e-4) << "picture " << picture;
    EXPECT_NEAR(fast[i].quality, reference[i].quality, 1e-5) << "picture " << picture;
  }
}

// The fast path (SSE2 peak search, single pass) against the plain reference: the same rows,
// the same centres within 1e-4 px, on 600 random pictures of every format, both methods,
// with and without a region of interest.
TEST(LaserLineReference, FastPathMatchesTheReferenceOnRandomPictures) {
  std::mt19937 rng(20261212);
  std::size_t rows_found = 0;
  for (int picture = 0; picture < 600; ++picture) {
    const PixelFormat format = picture % 3 == 0 ? PixelFormat::kMono8
                               : picture % 3 == 1 ? PixelFormat::kBayerRG8 : PixelFormat::kRgb8;
    const int width = 2 * (40 + int(rng() % 200)), height = 2 * (2 + int(rng() % 10));
    const Image8 image = RandomPicture(rng, width, height, format == PixelFormat::kRgb8 ? 3 : 1);
    LaserLineOptions options;
    options.method = picture % 2 ? LineMethod::kGaussianFit : LineMethod::kCenterOfGravity;
    options.window_half_width_px = 2 + int(rng() % 8);
    options.max_saturated_samples = int(rng() % 3);
    if (picture % 5 == 0) options.roi = {int(rng() % 20), 1, width / 2, height - 2};
    if (picture % 7 == 0) {  // a horizontal line: the same picture searched column by column
      options.orientation = LineOrientation::kHorizontal;
      options.roi = {};
    }
    const auto fast = ExtractLaserLine(image, format, options);
    ExpectSame(fast, ExtractLaserLineReference(image, format, options), picture);
    rows_found += fast.size();
  }
  EXPECT_GT(rows_found, 1000u);  // the comparison covered real lines, not only empty rows
}

}  // namespace
}  // namespace colorscan::core
