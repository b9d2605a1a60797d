#include "core/laserline/laser_albedo.h"

#include <algorithm>
#include <cmath>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// The corrected red at pixel (u, v) of the color picture, bilinear between the four nearest
// pixels, in the red channel's DN above black; 0 when a value read is saturated or the result
// is darker than kMinDn.
float CorrectedRed(const Image8& rgb, const ColorResponse& response, double u, double v) {
  const double x = std::clamp(u, 0.0, double(rgb.width - 1)), y = std::clamp(v, 0.0, double(rgb.height - 1));
  const int u0 = int(x), v0 = int(y);
  const int u1 = std::min(u0 + 1, rgb.width - 1), v1 = std::min(v0 + 1, rgb.height - 1);
  const double fx = x - u0, fy = y - v0;
  const double weights[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const int us[4] = {u0, u1, u0, u1}, vs[4] = {v0, v0, v1, v1};
  Eigen::Vector3d camera = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) {
    if (weights[k] <= 0) continue;
    for (int c = 0; c < 3; ++c) {
      const std::uint8_t value = rgb.at(us[k], vs[k], c);
      if (value == 255) return 0.0f;  // clipped: the color is unknown
      camera[c] += weights[k] * value;
    }
  }
  // White-balanced (white = 1), corrected by the matrix; its red back in the red channel's DN.
  const Eigen::Vector3d span = response.white_dn - Eigen::Vector3d::Constant(response.black_dn);
  const Eigen::Vector3d balanced = (camera - Eigen::Vector3d::Constant(response.black_dn)).cwiseQuotient(span);
  const double red_dn = response.ccm.row(0).dot(balanced) * span[0];
  return red_dn >= LaserAlbedo::kMinDn ? float(red_dn) : 0.0f;
}

}  // namespace

LaserAlbedo::LaserAlbedo(const Image8& rgb, PixelFormat format, const ColorResponse& response, double shift_u_px,
                         double shift_v_px) {
  if (format == PixelFormat::kMono8) return;  // grey is not the laser's channel
  if (rgb.channels != 3 || rgb.width < 2 || rgb.height < 2)
    throw InputError("the color picture for the laser's reflectance must be a demosaiced, 3-channel picture");
  if (!((response.white_dn.array() > response.black_dn).all()))
    throw InputError("the color response's white must lie above its black level");
  width_ = rgb.width;
  height_ = rgb.height;
  black_dn_ = float(response.black_dn);
  values_.assign(std::size_t(width_) * height_, 0.0f);
  // The laser sites: on Bayer the red ones (even row and column), on RGB8 every pixel.
  const int spacing = format == PixelFormat::kBayerRG8 ? 2 : 1;
  for (int v = 0; v < height_; v += spacing)
    for (int u = 0; u < width_; u += spacing)
      values_[std::size_t(v) * width_ + u] = CorrectedRed(rgb, response, u - shift_u_px, v - shift_v_px);
}

LaserAlbedo LaserAlbedo::Transposed() const {
  LaserAlbedo out;
  out.width_ = height_;
  out.height_ = width_;
  out.black_dn_ = black_dn_;
  out.values_.resize(values_.size());
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) out.values_[std::size_t(u) * height_ + v] = values_[std::size_t(v) * width_ + u];
  return out;
}

}  // namespace colorscan::core
