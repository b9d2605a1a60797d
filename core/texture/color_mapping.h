#pragma once
// Color for every point: the color picture (laser off, filter open) sampled at the point's
// (u, v), the paper's Table 1, turned from camera values into sRGB with the calibrated color
// response (black level and white per channel, then the color chart's matrix).

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/geometry/point_cloud.h"
#include "core/image/image.h"

namespace colorscan::core {

class ColorPicture {
 public:
  // `rgb` is the demosaiced color picture (3 channels).
  ColorPicture(Image8 rgb, const ColorResponse& response);

  // sRGB at a sub-pixel position (bilinear in camera values, then the response).
  Rgb8 At(double u_px, double v_px) const;
  const Image8& rgb() const { return rgb_; }

 private:
  Image8 rgb_;
  ColorResponse response_;
  std::array<std::uint8_t, 4096> to_srgb_{};  // linear 0..1 in 1/4095 steps to sRGB 8-bit
};

}  // namespace colorscan::core
