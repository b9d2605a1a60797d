#include "core/calibration/target_color.h"

#include <algorithm>
#include <cmath>

#include "core/common/errors.h"
#include "core/image/bayer.h"

namespace colorscan::core {
namespace {

// The median of each channel over the pixels within [r_min, r_max] px of a centre.
Eigen::Vector3d RingMedian(const Image8& rgb, const std::vector<Eigen::Vector2d>& centres, double r_min, double r_max) {
  std::vector<float> values[3];
  for (const auto& c : centres) {
    const int reach = int(std::ceil(r_max));
    for (int v = int(c.y()) - reach; v <= int(c.y()) + reach; ++v)
      for (int u = int(c.x()) - reach; u <= int(c.x()) + reach; ++u) {
        if (u < 0 || v < 0 || u >= rgb.width || v >= rgb.height) continue;
        const double r = (Eigen::Vector2d(u, v) - c).norm();
        if (r < r_min || r > r_max) continue;
        for (int ch = 0; ch < 3; ++ch) values[ch].push_back(rgb.at(u, v, ch));
      }
  }
  Eigen::Vector3d median;
  for (int ch = 0; ch < 3; ++ch) {
    if (values[ch].empty()) throw InputError("color response: no pixels around the pits");
    auto mid = values[ch].begin() + std::ptrdiff_t(values[ch].size() / 2);
    std::nth_element(values[ch].begin(), mid, values[ch].end());
    median[ch] = *mid;
  }
  return median;
}

}  // namespace

ColorResponse MeasureColorResponse(const Image8& picture, PixelFormat format, const PitDetection& detection,
                                   const TwoPlaneTarget& target) {
  if (!detection.accepted || detection.pits.size() < 2)
    throw InputError("color response: the target was not detected (" + detection.reason + ")");
  const Image8 rgb = ToRgb(picture, format);
  std::vector<Eigen::Vector2d> centres;
  for (const auto& p : detection.pits) centres.push_back(p.pixel);
  // The pit's radius and pitch in pixels, from neighbouring centres (the nearest one is a pitch away).
  double pitch_px = 1e300;
  for (std::size_t i = 1; i < centres.size(); ++i) pitch_px = std::min(pitch_px, (centres[i] - centres[0]).norm());
  const double radius_px = 0.5 * pitch_px * target.pit_diameter_mm / target.pitch_mm;
  const Eigen::Vector3d pit = RingMedian(rgb, centres, 0, 0.5 * radius_px);
  const Eigen::Vector3d plate = RingMedian(rgb, centres, 1.4 * radius_px, 0.45 * pitch_px);
  const Eigen::Vector3d white_span = (plate - pit) / (target.plate_reflectance - target.pit_reflectance);
  const Eigen::Vector3d black = plate - target.plate_reflectance * white_span;
  ColorResponse response;
  response.black_dn = std::max(0.0, black.mean());
  response.white_dn = (response.black_dn + white_span.array()).matrix();
  return response;
}

}  // namespace colorscan::core
