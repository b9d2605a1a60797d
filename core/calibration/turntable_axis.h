#pragma once
// A turntable's axis in the world frame (issue 3 item 8), as `calibrate turntable` measures it
// (app/calibration/turntable_calibration.h) and the calibration file stores it (the optional
// `turntable` block, version 3). The merge seeds each frame's pose from it
// (core/registration/turntable_seed.h).

#include <Eigen/Geometry>

namespace colorscan::core {

struct TurntableAxis {
  Eigen::Vector3d axis_point_mm = Eigen::Vector3d::Zero();  // the axis' point nearest the world origin
  Eigen::Vector3d axis_dir = Eigen::Vector3d::UnitZ();      // unit; a positive step turns right-handed about it
  double deg_per_step = 0;                                  // angle of one (micro)step of the turntable motor
  // The fit's figures (lower is better): the target points' RMS residual, and standard
  // deviations of the direction, of the point (across the axis) and of the angle per step.
  double rms_mm = 0;
  double axis_dir_sd_deg = 0, axis_point_sd_mm = 0, deg_per_step_sd = 0;
  int views = 0;

  // World from world: what turning from step `from` to step `to` does to a point on the platter.
  Eigen::Isometry3d Motion(double from_step, double to_step) const;
};

// A right-handed rotation by angle_deg about the line through `point` along `dir`.
Eigen::Isometry3d RotationAboutAxis(const Eigen::Vector3d& point, const Eigen::Vector3d& dir, double angle_deg);

}  // namespace colorscan::core
