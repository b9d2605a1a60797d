#include "core/calibration/calibration.h"

namespace colorscan::core {

Eigen::Vector4d RotatingPlaneModel::PlaneAtStep(int step) const {
  const double angle_rad = step * step_deg * M_PI / 180.0;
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
