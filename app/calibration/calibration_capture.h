#pragma once
// The pictures the calibration wizards take, with the rig's safety rules: a target picture
// with the laser off and the filter open; a laser picture with the filter closed and the laser
// on only while the picture is taken (off again on every way out).

#include <chrono>

#include "core/calibration/laser_plane_calibration.h"
#include "core/calibration/target_laser_line.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

// Laser off, filter open, one picture.
hw::Picture CaptureTargetPicture(hw::Rig& rig, std::chrono::milliseconds timeout);

struct LaserSweepOptions {
  int step_stride = 1;  // every Nth step of the rig's sweep (>= 1); fewer pictures, fewer planes
  core::TargetLineOptions line;
  core::LaserPlaneCalibrationOptions planes;
  std::chrono::milliseconds grab_timeout{2000};
};

// The target's place in the world: where it stands now, and which placement of the laser sweep.
struct TargetPose {
  Eigen::Isometry3d world_from_target = Eigen::Isometry3d::Identity();
  int placement = 0;
};

// Sweeps the laser over the target (standing at `pose`, measured from its pits) and returns
// each step's laser points on the target planes, in world coordinates. Stops early (with what
// it has, *cancelled set) when cancellation is requested.
std::vector<core::TargetLaserPoints> SweepOverTarget(hw::Rig& rig, const core::Calibration& camera,
                                                     const core::TwoPlaneTarget& target, const TargetPose& pose,
                                                     const LaserSweepOptions& options, core::Progress& progress,
                                                     bool* cancelled);

}  // namespace colorscan::app
