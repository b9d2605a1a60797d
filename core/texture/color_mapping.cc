#include "core/texture/color_mapping.h"

#include <algorithm>
#include <cmath>

namespace colorscan::core {

ColorPicture::ColorPicture(Image8 rgb, const ColorResponse& response) : rgb_(std::move(rgb)), response_(response) {
  for (std::size_t i = 0; i < to_srgb_.size(); ++i) {
    const double c = double(i) / (to_srgb_.size() - 1);
    const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;  // IEC 61966-2-1
    to_srgb_[i] = static_cast<std::uint8_t>(std::lround(255 * s));
  }
}

Rgb8 ColorPicture::At(double u, double v) const {
  u = std::clamp(u, 0.0, rgb_.width - 1.0);
  v = std::clamp(v, 0.0, rgb_.height - 1.0);
  const int u0 = std::min(int(u), rgb_.width - 2), v0 = std::min(int(v), rgb_.height - 2);
  const double fu = u - u0, fv = v - v0;
  Eigen::Vector3d balanced;
  for (int c = 0; c < 3; ++c) {
    const double value = (1 - fv) * ((1 - fu) * rgb_.at(u0, v0, c) + fu * rgb_.at(u0 + 1, v0, c)) +
                         fv * ((1 - fu) * rgb_.at(u0, v0 + 1, c) + fu * rgb_.at(u0 + 1, v0 + 1, c));
    balanced[c] = (value - response_.black_dn) / (response_.white_dn[c] - response_.black_dn);
  }
  // The color chart's correction (identity without one), in linear light.
  const Eigen::Vector3d linear = response_.ccm * balanced;
  Rgb8 out{};
  for (int c = 0; c < 3; ++c) {
    const auto index = std::lround(std::clamp(linear[c], 0.0, 1.0) * (to_srgb_.size() - 1));
    out[c] = to_srgb_[index];
  }
  return out;
}

}  // namespace colorscan::core
