#pragma once
// Pictures of the calibration targets in the simulated rig: the two-plane pit target (the
// paper's drone) placed anywhere in the world, seen through the rig's lens distortion on its
// Bayer or mono sensor, with shot and read noise, lit by uniform diffuse light and, when the
// laser is on, by the laser plane of the current step (Gaussian profile across the plane).
// The pits are rendered as dark discs on the bright plane (their edge is the circle the
// detector fits); each pixel integrates its footprint (16 x 16 samples where a pit's edge
// crosses it, 4 x 4 where the laser line does), so centres are exact to well below the noise.
// The target's plates do not shadow each other (the laser comes from the open side).

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/calibration/two_plane_target.h"
#include "core/image/image.h"
#include "hardware/sim/sim_renderer.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

struct TargetPlacement {
  core::TwoPlaneTarget target;
  Eigen::Isometry3d world_from_target = Eigen::Isometry3d::Identity();
};

class TargetRenderer {
 public:
  TargetRenderer(const SimRigConfig& rig, const core::Calibration& truth);

  // Casts the view of the target (once per placement).
  void PrepareView(const TargetPlacement& placement);
  core::Image8 Render(const Lighting& lighting, std::uint64_t picture_index) const;

  // The true pixel (distorted picture) of a point in target coordinates, and whether the
  // pixel sees plane A/B at all: tests compare detections with these.
  Eigen::Vector2d TruePixel(const Eigen::Vector3d& x_in_target_mm) const;
  const TargetPlacement& placement() const { return placement_; }

 private:
  struct PixelView {
    Eigen::Vector3d point_in_target = Eigen::Vector3d::Zero();  // at the pixel centre
    Eigen::Vector3d du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();  // per pixel, on the plane
    int plane = -1;             // 0 = A, 1 = B, -1 = background
    float base = 0;             // diffuse reflectance integrated over the pixel
    float laser_gain = 0;       // cos(incidence) * distance falloff (in target coordinates)
  };

  // Casts every pixel's ray (per pixel centre, camera frame) onto the target placed.
  void CastView(const std::vector<Eigen::Vector3d>& rays_in_camera, std::vector<PixelView>* view) const;
  float AlbedoAt(const Eigen::Vector3d& x_in_target, int plane) const;
  int Channel(int u, int v) const;
  std::vector<float> ExpectedSignal(const Lighting& lighting) const;

  SimRigConfig rig_;
  core::Calibration truth_;
  int width_, height_;
  std::vector<Eigen::Vector3d> rays_in_camera_;  // per pixel centre, (x, y, 1)
  std::vector<Eigen::Vector3d> shifted_rays_in_camera_;  // through the closed filter's glass; empty: no shift
  TargetPlacement placement_;
  std::vector<PixelView> view_;
  std::vector<PixelView> shifted_view_;  // the view through the closed filter (with a shift only)
  SensorNoise sensor_{20, 4242};
};

}  // namespace colorscan::hw::sim
