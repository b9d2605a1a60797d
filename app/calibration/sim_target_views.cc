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

// For the laser sweeps: the home place first, then turned, tilted and moved so that together
// the lines of (nearly) every step lie on the plates far apart (chosen on the default rig's
// geometry: with the first three, 285 of the 390 steps have lines that spread 10 mm or more
// across their plane; turning the target about the camera's line of sight would add more, but
// by 30 degrees the lattice can no longer tell rows from columns).
constexpr Move kLaserMoves[] = {
    {0, 0, 0, 0, 0}, {20, 0, -20, 0, 60}, {-22, 0, 0, 0, 60}, {0, 18, 0, 0, 60}, {0, -18, 0, 0, 60},
};

hw::sim::TargetPlacement Placed(const core::TwoPlaneTarget& target, const Eigen::Matrix3d& world_from_camera,
                                 const Move& m) {
  const Eigen::Vector3d middle(target.plane_width_mm / 2, target.plane_width_mm / 2, target.plane_height_mm / 2);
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
  return p;
}

std::vector<hw::sim::TargetPlacement> Placements(const core::TwoPlaneTarget& target,
                                                 const Eigen::Isometry3d& camera_from_world, const Move* moves,
                                                 int count) {
  const Eigen::Matrix3d world_from_camera = camera_from_world.linear().transpose();
  std::vector<hw::sim::TargetPlacement> placements;
  for (int i = 0; i < count; ++i) placements.push_back(Placed(target, world_from_camera, moves[i]));
  return placements;
}

}  // namespace

std::vector<hw::sim::TargetPlacement> SimCameraViewPlacements(const core::TwoPlaneTarget& target,
                                                               const Eigen::Isometry3d& camera_from_world, int count) {
  return Placements(target, camera_from_world, kMoves, std::clamp(count, 1, SimCameraViewPlacementCount()));
}

int SimCameraViewPlacementCount() { return int(std::size(kMoves)); }

std::vector<hw::sim::TargetPlacement> SimLaserPlacements(const core::TwoPlaneTarget& target,
                                                          const Eigen::Isometry3d& camera_from_world, int count) {
  return Placements(target, camera_from_world, kLaserMoves, std::clamp(count, 1, int(std::size(kLaserMoves))));
}

hw::sim::TargetPlacement SimPartlyOutOfView(const core::TwoPlaneTarget& target) {
  hw::sim::TargetPlacement p;
  p.target = target;
  p.world_from_target = Eigen::Isometry3d::Identity();
  p.world_from_target.translation() = Eigen::Vector3d(0, 0, 70);  // the top rows leave the picture
  return p;
}

}  // namespace colorscan::app
