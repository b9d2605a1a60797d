#pragma once
// A known rotating laser-plane model (calibration.h) for the calibration tests, and points on
// the plane of one of its steps: the truth the fits in those tests must recover.

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"

namespace colorscan::testing_support {

// A laser axis somewhere beside the working volume, tilted from the vertical, with the step of
// a 200-step motor at 16 microsteps behind a 2:1 gear (0.05625 deg); no microstep terms.
inline core::RotatingPlaneModel MakeRotatingModel() {
  core::RotatingPlaneModel m;
  m.axis_point_mm = {170, 450, 220};
  m.axis_dir = Eigen::Vector3d(-0.3, -0.3, 0.9).normalized();
  const Eigen::Vector3d n0 = m.axis_dir.cross(Eigen::Vector3d(-0.3, -0.95, 0)).normalized();
  m.plane_at_zero << n0, -n0.dot(m.axis_point_mm);
  m.step_deg = 0.05625;
  return m;
}

// The point of step `step`'s plane at `from_axis_mm` from the axis (perpendicular to it, in
// the plane) and `along_axis_mm` along it: every such point lies exactly on the plane.
inline Eigen::Vector3d PointOnStepPlane(const core::RotatingPlaneModel& m, int step, double from_axis_mm,
                                        double along_axis_mm) {
  const Eigen::Vector3d along = m.PlaneAtStep(step).head<3>().cross(m.axis_dir).normalized();
  return m.axis_point_mm + from_axis_mm * along + along_axis_mm * m.axis_dir;
}

}  // namespace colorscan::testing_support
