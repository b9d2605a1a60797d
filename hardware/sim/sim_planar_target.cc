#include "hardware/sim/sim_planar_target.h"

#include <algorithm>
#include <cmath>

#include "core/camera/camera_model.h"

namespace colorscan::hw::sim {
namespace {

constexpr int kEdgeSamples = 16;

// Where a ray from `origin` (target coordinates) meets the board's plane z = 0.
bool OnBoard(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, Eigen::Vector3d* x) {
  if (std::abs(dir.z()) < 1e-12) return false;
  const double s = -origin.z() / dir.z();
  if (s <= 0) return false;
  *x = origin + s * dir;
  return true;
}

}  // namespace

PlanarTargetRenderer::PlanarTargetRenderer(const SimRigConfig& rig, const core::Calibration& truth)
    : rig_(rig), truth_(truth), width_(rig.camera.width_px), height_(rig.camera.height_px),
      rays_in_camera_(PixelRayGrid(truth.camera)) {}

core::PixelFormat PlanarTargetRenderer::format() const {
  return rig_.camera.bayer ? core::PixelFormat::kBayerRG8 : core::PixelFormat::kMono8;
}

float PlanarTargetRenderer::Reflectance(int u, int v, const Eigen::Vector3d& origin,
                                        const Eigen::Matrix3d& rotation) const {
  const core::PlanarPattern& pattern = *pattern_;
  Eigen::Vector3d x;
  if (!OnBoard(origin, rotation * rays_in_camera_[std::size_t(v) * width_ + u], &x)) return -1;
  // The pixel's footprint on the board, from the rays of its neighbours.
  auto at = [&](int uu, int vv) {
    Eigen::Vector3d p = x;
    OnBoard(origin, rotation * rays_in_camera_[std::size_t(vv) * width_ + uu], &p);
    return p;
  };
  const int u0 = std::max(0, u - 1), u1 = std::min(width_ - 1, u + 1);
  const int v0 = std::max(0, v - 1), v1 = std::min(height_ - 1, v + 1);
  const Eigen::Vector3d du = (at(u1, v) - at(u0, v)) / double(u1 - u0);
  const Eigen::Vector3d dv = (at(u, v1) - at(u, v0)) / double(v1 - v0);
  const float centre = pattern.ReflectanceAt(x.x(), x.y());
  bool uniform = true;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b) {
      const Eigen::Vector3d p = x + a * du + b * dv;
      uniform = uniform && pattern.ReflectanceAt(p.x(), p.y()) == centre;
    }
  if (uniform) return centre;
  // 16 x 16 samples on a print edge: its position is then exact to ~1/500 pixel.
  double sum = 0;
  for (int a = 0; a < kEdgeSamples; ++a)
    for (int b = 0; b < kEdgeSamples; ++b) {
      const Eigen::Vector3d p = x + ((a + 0.5) / kEdgeSamples - 0.5) * du + ((b + 0.5) / kEdgeSamples - 0.5) * dv;
      const float r = pattern.ReflectanceAt(p.x(), p.y());
      sum += r < 0 ? rig_.ambient_background : r;
    }
  return float(sum / (kEdgeSamples * kEdgeSamples));
}

void PlanarTargetRenderer::PrepareView(const PlanarPlacement& placement) {
  placement_ = placement;
  pattern_ = std::make_unique<core::PlanarPattern>(placement.target);
  const Eigen::Isometry3d target_from_camera = placement_.world_from_target.inverse() * truth_.camera_from_world.inverse();
  const Eigen::Vector3d origin = target_from_camera.translation();
  const Eigen::Matrix3d rotation = target_from_camera.linear();
  reflectance_.assign(std::size_t(width_) * height_, -1.f);
#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) reflectance_[std::size_t(v) * width_ + u] = Reflectance(u, v, origin, rotation);
}

core::Image8 PlanarTargetRenderer::Render(std::uint64_t picture_index) const {
  const auto& cam = rig_.camera;
  std::vector<float> signal(std::size_t(width_) * height_);
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) {
      const float r = reflectance_[std::size_t(v) * width_ + u];
      const float reflectance = r < 0 ? float(rig_.ambient_background) : r;
      // The Bayer site's white level (RGGB), or the luma of white for a mono sensor.
      double white = 0.25 * cam.color_white_dn[0] + 0.5 * cam.color_white_dn[1] + 0.25 * cam.color_white_dn[2];
      if (cam.bayer) white = cam.color_white_dn[v % 2 == 0 ? (u % 2 == 0 ? 0 : 1) : (u % 2 == 0 ? 1 : 2)];
      signal[std::size_t(v) * width_ + u] = reflectance * float(white - cam.black_level_dn);
    }
  return sensor_.Expose(signal, width_, height_, cam, picture_index, 7777793ull);
}

Eigen::Vector2d PlanarTargetRenderer::TruePixel(const Eigen::Vector3d& x_in_target_mm) const {
  return core::ProjectToPixel(truth_.camera, truth_.camera_from_world * (placement_.world_from_target * x_in_target_mm));
}

}  // namespace colorscan::hw::sim
