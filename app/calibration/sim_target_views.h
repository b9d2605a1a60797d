#pragma once
// Where a service engineer would put the target for the camera views, on the simulated rig:
// view 0 at the home place (its frame is the world frame, and the laser wizard sweeps it
// there), then turned and tilted about its middle and moved toward the corners of the picture,
// always with both planes in view. The simulator stands in for the engineer's hands.

#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/two_plane_target.h"
#include "hardware/sim/sim_targets.h"

namespace colorscan::app {

// `count` placements (1..12), the first at the home place; the camera's pose is what the
// engineer sees on the screen while moving the target.
std::vector<hw::sim::TargetPlacement> SimCameraViewPlacements(const core::TwoPlaneTarget& target,
                                                               const Eigen::Isometry3d& camera_from_world, int count);
// How many distinct placements SimCameraViewPlacements has (12): more views repeat none.
int SimCameraViewPlacementCount();

// `count` placements (1..5) for the laser sweeps, the first at the home place: turned, tilted
// and moved so that the lines of nearly every step lie on the plates far apart.
std::vector<hw::sim::TargetPlacement> SimLaserPlacements(const core::TwoPlaneTarget& target,
                                                          const Eigen::Isometry3d& camera_from_world, int count);

// A placement that leaves part of the target out of the picture (for the retake path).
hw::sim::TargetPlacement SimPartlyOutOfView(const core::TwoPlaneTarget& target);

}  // namespace colorscan::app
