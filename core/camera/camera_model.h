#pragma once
// The pinhole camera with the Brown-Conrady lens distortion of OpenCV
// (k1, k2, p1, p2, k3), the camera model of the paper's Eq. (1) plus distortion.
// Camera frame: x right, y down, z forward (into the scene), in mm.

#include <array>

#include <Eigen/Core>

namespace colorscan::core {

struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0, fy_px = 0;  // focal lengths in pixels
  double cx_px = 0, cy_px = 0;  // principal point in pixels (pixel centres at integers)
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // k1, k2, p1, p2, k3

  Eigen::Matrix3d K() const;
};

// Ideal (undistorted) normalized coordinates (x/z, y/z) to distorted normalized coordinates.
Eigen::Vector2d Distort(const CameraIntrinsics& camera, const Eigen::Vector2d& ideal);

// Inverse of Distort, by Newton's method to 1e-12 (the simulator relies on its exactness).
Eigen::Vector2d Undistort(const CameraIntrinsics& camera, const Eigen::Vector2d& distorted);

// A point in camera coordinates (mm) to a pixel of the distorted picture.
Eigen::Vector2d ProjectToPixel(const CameraIntrinsics& camera, const Eigen::Vector3d& x_in_camera);

// The viewing ray of a pixel of the distorted picture, as (x, y, 1) in camera coordinates.
Eigen::Vector3d PixelRay(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel);

// The pixel of the distortion-free pinhole camera K that sees the same ray as `pixel`.
Eigen::Vector2d UndistortPixel(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel);

}  // namespace colorscan::core
