#include "hardware/sim/sim_color_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/camera/camera_model.h"
#include "hardware/sim/sim_color_response.h"

namespace colorscan::hw::sim {
namespace {

constexpr int kSamples = 4;  // per pixel side
const Eigen::Vector2d kMissed = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());

}  // namespace

ColorChartRenderer::ColorChartRenderer(const SimRigConfig& rig, const core::Calibration& truth)
    : rig_(rig), truth_(truth) {}

core::PixelFormat ColorChartRenderer::Format() const {
  return rig_.camera.bayer ? core::PixelFormat::kBayerRG8 : core::PixelFormat::kMono8;
}

Eigen::Vector3f ColorChartRenderer::AlbedoAt(const core::ColorChart& chart, const Eigen::Vector2d& x) const {
  if (x.x() < 0 || x.y() < 0 || x.x() > chart.WidthMm() || x.y() > chart.HeightMm())
    return Eigen::Vector3f::Constant(float(rig_.ambient_background));
  const int patch = chart.PatchAt(x);
  if (patch < 0) return Eigen::Vector3f::Constant(float(chart.board_reflectance));
  const auto& srgb = chart.patches[patch].srgb;
  // The patch's linear reflectance is its published sRGB decoded: under white light an ideal
  // camera would read back exactly those values.
  return {float(core::SrgbToLinear01(srgb[0])), float(core::SrgbToLinear01(srgb[1])),
          float(core::SrgbToLinear01(srgb[2]))};
}

std::vector<float> ColorChartRenderer::ExpectedSignal(const ColorChartPlacement& placement, float scale) const {
  const int width = rig_.camera.width_px, height = rig_.camera.height_px;
  const Eigen::Isometry3d chart_from_camera = placement.world_from_chart.inverse() * truth_.camera_from_world.inverse();
  const Eigen::Vector3d origin = chart_from_camera.translation();
  // Where each pixel centre's ray meets the board's plane (chart mm), from its front side.
  std::vector<Eigen::Vector2d> hits(std::size_t(width) * height, kMissed);
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d dir = chart_from_camera.linear() * core::PixelRay(truth_.camera, {double(u), double(v)});
      if (dir.z() <= 1e-12 || origin.z() >= 0) continue;
      hits[std::size_t(v) * width + u] = (origin + (-origin.z() / dir.z()) * dir).head<2>();
    }
  const Eigen::Matrix3f camera_from_scene = CameraFromScene(rig_.camera).cast<float>();
  const Eigen::Vector3f background = Eigen::Vector3f::Constant(float(rig_.ambient_background));
  std::vector<float> signal(hits.size());
#pragma omp parallel for schedule(static)
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::size_t i = std::size_t(v) * width + u;
      Eigen::Vector3f albedo = background;
      const int u0 = std::max(0, u - 1), u1 = std::min(width - 1, u + 1);
      const int v0 = std::max(0, v - 1), v1 = std::min(height - 1, v + 1);
      const Eigen::Vector2d du = (hits[v * std::size_t(width) + u1] - hits[v * std::size_t(width) + u0]) / (u1 - u0);
      const Eigen::Vector2d dv = (hits[v1 * std::size_t(width) + u] - hits[v0 * std::size_t(width) + u]) / (v1 - v0);
      if (hits[i].allFinite() && du.allFinite() && dv.allFinite()) {
        albedo.setZero();
        for (int a = 0; a < kSamples; ++a)
          for (int b = 0; b < kSamples; ++b)
            albedo += AlbedoAt(placement.chart, hits[i] + ((a + 0.5) / kSamples - 0.5) * du +
                                                    ((b + 0.5) / kSamples - 0.5) * dv);
        albedo /= float(kSamples * kSamples);
      }
      const Eigen::Vector3f rgb = scale * (camera_from_scene * albedo);
      if (!rig_.camera.bayer) {
        signal[i] = 0.25f * rgb[0] + 0.5f * rgb[1] + 0.25f * rgb[2];
        continue;
      }
      const int channel = v % 2 == 0 ? (u % 2 == 0 ? 0 : 1) : (u % 2 == 0 ? 1 : 2);  // RG / GB
      signal[i] = rgb[channel];
    }
  return signal;
}

core::Image8 ColorChartRenderer::Render(const ColorChartPlacement& placement, const Lighting& lighting,
                                        std::uint64_t picture_index) const {
  const double ambient_t = lighting.filter_closed ? rig_.filter.ambient_transmission : 1.0;
  const float scale = float(ambient_t * lighting.exposure_scale);
  return sensor_.Expose(ExpectedSignal(placement, scale), rig_.camera.width_px, rig_.camera.height_px, rig_.camera,
                        picture_index, 5555533ull);
}

Eigen::Vector2d ColorChartRenderer::TruePixel(const ColorChartPlacement& placement, const Eigen::Vector2d& x_mm) const {
  const Eigen::Vector3d world = placement.world_from_chart * Eigen::Vector3d(x_mm.x(), x_mm.y(), 0);
  return core::ProjectToPixel(truth_.camera, truth_.camera_from_world * world);
}

}  // namespace colorscan::hw::sim
