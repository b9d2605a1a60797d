#include <gtest/gtest.h>

#include <cmath>

#include "core/image/bayer.h"
#include "core/texture/color_mapping.h"

namespace colorscan::core {
namespace {

double ToSrgb255(double linear) {
  return 255 * (linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055);
}

TEST(ColorMapping, CameraValuesBecomeSrgbThroughTheResponse) {
  ColorResponse response;
  response.black_dn = 4;
  response.white_dn = {204, 104, 54};
  Image8 rgb(8, 8, 3);
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 8; ++u) {
      rgb.row(v)[3 * u] = 104;     // linear 0.5 of white
      rgb.row(v)[3 * u + 1] = 104;  // linear 1.0
      rgb.row(v)[3 * u + 2] = 4;    // black
    }
  const ColorPicture picture(rgb, response);
  const Rgb8 c = picture.At(3.4, 5.6);
  EXPECT_NEAR(c[0], ToSrgb255(0.5), 1.0);
  EXPECT_EQ(c[1], 255);
  EXPECT_EQ(c[2], 0);
}

TEST(ColorMapping, BilinearBetweenPixels) {
  Image8 rgb(2, 2, 3);
  rgb.row(0)[0] = 0;
  rgb.row(0)[3] = 200;
  rgb.row(1)[0] = 0;
  rgb.row(1)[3] = 200;
  ColorResponse response;
  response.white_dn = {200, 200, 200};
  const ColorPicture picture(rgb, response);
  EXPECT_NEAR(picture.At(0.25, 0.5)[0], ToSrgb255(0.25), 1.0);
}

TEST(Bayer, DemosaicOfAnRggbMosaicKeepsColorsWhereTheyAre) {
  // A mosaic of a uniform orange surface: R sites 200, G sites 100, B sites 20.
  Image8 mosaic(16, 16, 1);
  for (int v = 0; v < 16; ++v)
    for (int u = 0; u < 16; ++u) {
      const bool red = v % 2 == 0 && u % 2 == 0, blue = v % 2 == 1 && u % 2 == 1;
      mosaic.row(v)[u] = red ? 200 : blue ? 20 : 100;
    }
  const Image8 rgb = ToRgb(mosaic, PixelFormat::kBayerRG8);
  ASSERT_EQ(rgb.channels, 3);
  EXPECT_NEAR(rgb.at(7, 7, 0), 200, 2);
  EXPECT_NEAR(rgb.at(7, 7, 1), 100, 2);
  EXPECT_NEAR(rgb.at(7, 7, 2), 20, 2);
}

}  // namespace
}  // namespace colorscan::core
