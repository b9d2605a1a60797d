#include "app/calibration/sim_target_views.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace colorscan::app {
namespace {

struct Move {
  double turn_deg, tilt_deg, right_mm, down_mm, away_mm;
};

// Turn about the vertical through the target's middle, tilt about the horizontal diagonal,
// then shift along the camera's axes (right, down, away from the camera; mm). Views 1-4 put
// the target, farther away, into the picture's corners, where the lens distortion is largest.
constexpr Move kMoves[] = {
    {0, 0, 0, 0, 0},        {5, 3, -45, -35, 150},  {-5, -3, 45, -35, 150}, {5, -3, -45, 35, 150},
    {-5, 3, 45, 35, 150},   {22, 0, 0, 0, 60},      {-22, 0, 0, 0, 60},     {0, 18, 0, 0, 60},
    {0, -18, 0, 0, 60},     {15, -12, 10, 10, 80},  {-15, 12, -10, -10, 80}, {10, 10, 0, 0, 100},
};

}  // namespace

std::vector<hw::sim::TargetPlacement> SimCameraViewPlacements(const core::TwoPlaneTarget& target,
                                                               const Eigen::Isometry3d& camera_from_world, int count) {
  const Eigen::Matrix3d world_from_camera = camera_from_world.linear().transpose();
  const Eigen::Vector3d middle(target.plane_width_mm / 2, target.plane_width_mm / 2, target.plane_height_mm / 2);
  std::vector<hw::sim::TargetPlacement> placements;
  const int n = std::clamp(count, 1, int(std::size(kMoves)));
  for (int i = 0; i < n; ++i) {
    const Move& m = kMoves[i];
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(m.turn_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(m.tilt_deg * M_PI / 180, Eigen::Vector3d(1, -1, 0).normalized()))
            .toRotationMatrix();
    hw::sim::TargetPlacement p;
    p.target = target;
    // x_world = R (x_target - middle) + middle + shift
    p.world_from_target = Eigen::Isometry3d::Identity();
    p.world_from_target.linear() = rotation;
    p.world_from_target.translation() =
        middle + world_from_camera * Eigen::Vector3d(m.right_mm, m.down_mm, m.away_mm) - rotation * middle;
    placements.push_back(p);
  }
  return placements;
}

hw::sim::TargetPlacement SimPartlyOutOfView(const core::TwoPlaneTarget& target) {
  hw::sim::TargetPlacement p;
  p.target = target;
  p.world_from_target = Eigen::Isometry3d::Identity();
  p.world_from_target.translation() = Eigen::Vector3d(0, 0, 70);  // the top rows leave the picture
  return p;
}

}  // namespace colorscan::app
