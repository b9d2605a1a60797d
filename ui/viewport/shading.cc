#include "ui/viewport/shading.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace colorscan::ui {
namespace {

constexpr core::Rgb8 kNoColor{217, 217, 217};

std::uint8_t ToByte(float value_0_to_1) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value_0_to_1, 0.0f, 1.0f) * 255.0f));
}

std::vector<core::Rgb8> MeasuredColors(const core::PointCloud& cloud) {
  if (cloud.has_colors()) return cloud.colors;
  return std::vector<core::Rgb8>(cloud.size(), kNoColor);
}

std::vector<core::Rgb8> NormalColors(const core::PointCloud& cloud) {
  std::vector<core::Rgb8> colors(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f n = cloud.normals[i].normalized();
    colors[i] = {ToByte(0.5f * (n.x() + 1)), ToByte(0.5f * (n.y() + 1)), ToByte(0.5f * (n.z() + 1))};
  }
  return colors;
}

// Blue, green, red along t in [0, 1]: flat surfaces blue, the most curved 5 % red.
core::Rgb8 Ramp(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t < 0.5f) return {0, ToByte(2 * t), ToByte(1 - 2 * t)};
  return {ToByte(2 * t - 1), ToByte(2 - 2 * t), 0};
}

std::vector<core::Rgb8> CurvatureColors(const core::PointCloud& cloud) {
  std::vector<float> magnitude(cloud.curvature.size());
  std::transform(cloud.curvature.begin(), cloud.curvature.end(), magnitude.begin(),
                 [](float c) { return std::abs(c); });
  std::vector<float> sorted = magnitude;
  const std::size_t p95 = sorted.size() * 95 / 100;
  std::nth_element(sorted.begin(), sorted.begin() + p95, sorted.end());
  const float scale = sorted[p95] > 0 ? 1.0f / sorted[p95] : 0.0f;
  std::vector<core::Rgb8> colors(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) colors[i] = Ramp(magnitude[i] * scale);
  return colors;
}

std::vector<core::Rgb8> FrameColors(const std::vector<std::uint16_t>& frame_of_point) {
  std::vector<core::Rgb8> colors(frame_of_point.size());
  for (std::size_t i = 0; i < colors.size(); ++i) colors[i] = FrameColor(frame_of_point[i]);
  return colors;
}

}  // namespace

core::Rgb8 FrameColor(int frame) {
  static constexpr std::array<core::Rgb8, 12> kPalette = {{
      {230, 25, 75}, {60, 180, 75}, {255, 225, 25}, {0, 130, 200}, {245, 130, 48},
      {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212},
      {0, 128, 128}, {170, 110, 40}}};
  return kPalette[static_cast<std::size_t>(frame) % kPalette.size()];
}

bool CanShade(const core::PointCloud& cloud, const std::vector<std::uint16_t>& frame_of_point,
              Shading shading) {
  switch (shading) {
    case Shading::kColor: return true;
    case Shading::kNormal: return cloud.has_normals();
    case Shading::kCurvature: return cloud.has_curvature();
    case Shading::kFrame: return !frame_of_point.empty() && frame_of_point.size() == cloud.size();
  }
  return false;
}

std::vector<core::Rgb8> ShadePoints(const core::PointCloud& cloud,
                                    const std::vector<std::uint16_t>& frame_of_point,
                                    Shading shading) {
  if (!CanShade(cloud, frame_of_point, shading)) return MeasuredColors(cloud);
  switch (shading) {
    case Shading::kColor: return MeasuredColors(cloud);
    case Shading::kNormal: return NormalColors(cloud);
    case Shading::kCurvature: return CurvatureColors(cloud);
    case Shading::kFrame: return FrameColors(frame_of_point);
  }
  return MeasuredColors(cloud);
}

}  // namespace colorscan::ui
