#include "core/calibration/turntable_axis.h"

#include <cmath>

namespace colorscan::core {

Eigen::Isometry3d RotationAboutAxis(const Eigen::Vector3d& point, const Eigen::Vector3d& dir, double angle_deg) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(angle_deg * M_PI / 180, dir.normalized()).toRotationMatrix();
  motion.translation() = point - motion.linear() * point;
  return motion;
}

Eigen::Isometry3d TurntableAxis::Motion(double from_step, double to_step) const {
  return RotationAboutAxis(axis_point_mm, axis_dir, deg_per_step * (to_step - from_step));
}

}  // namespace colorscan::core
