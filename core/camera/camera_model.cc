#include "core/camera/camera_model.h"

#include <Eigen/Dense>

namespace colorscan::core {

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1;
  return k;
}

Eigen::Vector2d Distort(const CameraIntrinsics& camera, const Eigen::Vector2d& ideal) {
  const auto& [k1, k2, p1, p2, k3] = camera.distortion;
  const double x = ideal.x(), y = ideal.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

namespace {

// d Distort / d ideal, analytically.
Eigen::Matrix2d DistortJacobian(const CameraIntrinsics& camera, const Eigen::Vector2d& ideal) {
  const auto& [k1, k2, p1, p2, k3] = camera.distortion;
  const double x = ideal.x(), y = ideal.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double d_radial_d_r2 = k1 + r2 * (2 * k2 + 3 * r2 * k3);
  Eigen::Matrix2d j;
  j(0, 0) = radial + x * d_radial_d_r2 * 2 * x + 2 * p1 * y + p2 * 6 * x;
  j(0, 1) = x * d_radial_d_r2 * 2 * y + 2 * p1 * x + p2 * 2 * y;
  j(1, 0) = y * d_radial_d_r2 * 2 * x + p1 * 2 * x + 2 * p2 * y;
  j(1, 1) = radial + y * d_radial_d_r2 * 2 * y + p1 * 6 * y + 2 * p2 * x;
  return j;
}

}  // namespace

Eigen::Vector2d Undistort(const CameraIntrinsics& camera, const Eigen::Vector2d& distorted) {
  Eigen::Vector2d ideal = distorted;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Eigen::Vector2d residual = Distort(camera, ideal) - distorted;
    if (residual.squaredNorm() < 1e-26) break;
    ideal -= DistortJacobian(camera, ideal).inverse() * residual;
  }
  return ideal;
}

Eigen::Vector2d ProjectToPixel(const CameraIntrinsics& camera, const Eigen::Vector3d& x_in_camera) {
  const Eigen::Vector2d ideal = x_in_camera.head<2>() / x_in_camera.z();
  const Eigen::Vector2d d = Distort(camera, ideal);
  return {camera.fx_px * d.x() + camera.cx_px, camera.fy_px * d.y() + camera.cy_px};
}

Eigen::Vector3d PixelRay(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d distorted((pixel.x() - camera.cx_px) / camera.fx_px,
                                  (pixel.y() - camera.cy_px) / camera.fy_px);
  const Eigen::Vector2d ideal = Undistort(camera, distorted);
  return {ideal.x(), ideal.y(), 1.0};
}

Eigen::Vector2d UndistortPixel(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d ray = PixelRay(camera, pixel);
  return {camera.fx_px * ray.x() + camera.cx_px, camera.fy_px * ray.y() + camera.cy_px};
}

}  // namespace colorscan::core
