#pragma once
// Pictures of a planar calibration board (chessboard, ChArUco, circle grid) in the simulated
// rig: the board placed anywhere in the world, seen through the rig's lens distortion on its
// Bayer or mono sensor, with the same shot and read noise as every other picture (SensorNoise),
// lit by uniform diffuse light, laser off. Each pixel integrates its footprint on the board
// (16 x 16 samples where a print edge crosses it), so the corners and circle centres are
// exact to well below the noise.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/calibration/planar_target.h"
#include "core/image/image.h"
#include "hardware/sim/sim_renderer.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

struct PlanarPlacement {
  core::PlanarTarget target;
  Eigen::Isometry3d world_from_target = Eigen::Isometry3d::Identity();
};

class PlanarTargetRenderer {
 public:
  PlanarTargetRenderer(const SimRigConfig& rig, const core::Calibration& truth);

  // Casts the view of the board (once per placement).
  void PrepareView(const PlanarPlacement& placement);
  // The picture in the rig's pixel format (Bayer RG8 or mono), `picture_index` seeds the noise.
  core::Image8 Render(std::uint64_t picture_index) const;
  core::PixelFormat format() const;

  // The true pixel (distorted picture) of a point on the board: tests compare detections with it.
  Eigen::Vector2d TruePixel(const Eigen::Vector3d& x_in_target_mm) const;

 private:
  float Reflectance(int u, int v, const Eigen::Vector3d& origin, const Eigen::Matrix3d& rotation) const;

  SimRigConfig rig_;
  core::Calibration truth_;
  int width_, height_;
  std::vector<Eigen::Vector3d> rays_in_camera_;  // per pixel centre, (x, y, 1)
  PlanarPlacement placement_;
  std::unique_ptr<core::PlanarPattern> pattern_;
  std::vector<float> reflectance_;  // per pixel, -1 where the board is not
  SensorNoise sensor_{20, 4243};
};

}  // namespace colorscan::hw::sim
