#include "core/calibration/calibration.h"

#include <cmath>

namespace colorscan::core {

std::array<double, 4> MicrostepPeriods(int m) { return {4.0 * m, 2.0 * m, double(m), m / 2.0}; }

double RotatingPlaneModel::AngleDegAtStep(int step) const {
  double angle_deg = step * step_deg;
  if (microsteps_per_full_step <= 0) return angle_deg;
  const std::array<double, 4> periods = MicrostepPeriods(microsteps_per_full_step);
  for (int h = 0; h < 4; ++h) {
    const double phase = 2 * M_PI * step / periods[h];
    angle_deg += microstep_terms_deg[2 * h] * std::cos(phase) + microstep_terms_deg[2 * h + 1] * std::sin(phase);
  }
  return angle_deg;
}

Eigen::Vector4d RotatingPlaneModel::PlaneAtStep(int step) const {
  const double angle_rad = AngleDegAtStep(step) * M_PI / 180.0;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(angle_rad, axis_dir.normalized()).toRotationMatrix();
  const Eigen::Vector3d normal = rotation * plane_at_zero.head<3>();
  // The axis lies in every plane of the sweep, so the rotated plane still holds axis_point_mm.
  return {normal.x(), normal.y(), normal.z(), -normal.dot(axis_point_mm)};
}

std::optional<Eigen::Vector4d> LaserCalibration::PlaneAtStep(int step) const {
  const int index = step - first_step;
  if (index >= 0 && index < static_cast<int>(planes.size())) return planes[index];
  if (rotating) return rotating->PlaneAtStep(step);
  return std::nullopt;
}

Eigen::Matrix<double, 3, 4> Calibration::ProjectionMatrix() const {
  return camera.K() * camera_from_world.matrix().topRows<3>();
}

}  // namespace colorscan::core
