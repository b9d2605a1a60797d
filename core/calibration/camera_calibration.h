#pragma once
// Camera calibration (the paper's section 4.1, and beyond).
//  1. The linear method of Eq. (4): for each target point (x_w, y_w, z_w) and its pixel
//     (u, v), lambda = m31 x_w + m32 y_w + m33 z_w + m34 eliminates into two equations linear in
//     m11..m34; 2n of them are solved by least squares (the unit-norm solution of the
//     homogeneous system, by SVD) after normalizing both point sets (Hartley), which keeps the
//     system well conditioned. It needs a target that is not flat (the drone's two planes).
//  2. M = K [R | t] is decomposed (RQ) into the intrinsics and the pose.
//  3. A nonlinear refinement over one or many views with the lens distortion (k1, k2, p1, p2,
//     k3), started from 2; for pits, the perspective bias of a circle's image centre is removed
//     and the refinement repeated.
// View 0 is the reference: the world frame is the target's frame in view 0.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/camera/camera_model.h"

namespace colorscan::core {

struct CalibrationView {
  std::string name;                              // shown when the view is flagged ("view 3", a file name)
  std::vector<Eigen::Vector3d> x_in_target_mm;   // target points
  std::vector<Eigen::Vector2d> pixels;           // where they were seen (distorted picture, px)
  // For circular marks: the circle's normal in target coordinates per point and its radius,
  // for the perspective-bias correction. Empty / 0 for corner targets.
  std::vector<Eigen::Vector3d> circle_normals;
  double circle_radius_mm = 0;
};

struct CameraCalibrationOptions {
  int width_px = 0, height_px = 0;       // the camera's picture size (> 0)
  bool correct_circle_bias = true;       // remove the perspective bias of circle centres
  double flag_view_factor = 2.0;         // a view whose RMS exceeds this many times the median (>= 1) ...
  double flag_view_min_px = 0.3;         // ... and this many pixels (>= 0) is flagged as bad
  int coverage_cells = 8;                // coverage is measured on this many cells across and down (>= 1)
  std::string Validate() const;
};

struct ViewReport {
  std::string name;
  double rms_px = 0;                          // lower is better
  bool flagged = false;                       // a bad view: retake it
  std::vector<Eigen::Vector2d> residuals_px;  // measured - reprojected, per point
  Eigen::Isometry3d camera_from_target = Eigen::Isometry3d::Identity();
};

struct CameraCalibrationResult {
  CameraIntrinsics camera;
  Eigen::Isometry3d camera_from_world = Eigen::Isometry3d::Identity();  // view 0's target = world
  double rms_px = 0;                                // over all points, lower is better
  std::vector<ViewReport> views;
  std::array<double, 9> intrinsics_std{};           // std. dev. of fx, fy, cx, cy, k1, k2, p1, p2, k3
  double coverage = 0;                              // share of image cells holding a point, 0..1
  Eigen::Matrix<double, 3, 4> linear_m = Eigen::Matrix<double, 3, 4>::Zero();  // Eq. (4), view 0
  double linear_rms_px = 0;                         // the linear method's RMS on view 0 (no distortion)
  std::string initial_method;                       // when not Eq. (4): the start's name (e.g. Zhang's closed form)
  std::string message;                              // a brief report
};

// Eq. (4) by normalized linear least squares. Needs >= 6 points not all on one plane;
// throws InputError otherwise. M is scaled so that |(m31, m32, m33)| = 1 with the target in
// front of the camera.
Eigen::Matrix<double, 3, 4> SolveProjectionLinear(const std::vector<Eigen::Vector3d>& x_in_target_mm,
                                                  const std::vector<Eigen::Vector2d>& pixels);

// M = K [R | t] with K upper triangular, positive focal lengths, R a rotation.
void DecomposeProjection(const Eigen::Matrix<double, 3, 4>& m, Eigen::Matrix3d* k, Eigen::Isometry3d* camera_from_world);

// The share of the picture's coverage_cells x coverage_cells cells that hold a point of some
// view, 0..1 (higher is better: the lens distortion is pinned down only where points are).
double ImageCoverage(const std::vector<CalibrationView>& views, const CameraCalibrationOptions& options);

// The whole calibration. Throws InputError for bad options or views (too few points), and
// RuntimeError when the refinement fails.
CameraCalibrationResult CalibrateCamera(const std::vector<CalibrationView>& views, const CameraCalibrationOptions& options);

// Flags the views of `result` whose RMS stands out (options.flag_view_factor times the
// median and above options.flag_view_min_px) and returns the brief report (result.message).
std::string FlagBadViews(std::size_t view_count, const CameraCalibrationOptions& options,
                         CameraCalibrationResult* result);

// The pose of a target in one view for a calibrated camera (OpenCV's iterative PnP, with the
// circles' perspective bias removed as in the calibration): how the laser wizard learns where
// the engineer put the target. Throws InputError for fewer than 6 points.
Eigen::Isometry3d EstimateTargetPose(const CameraIntrinsics& camera, const CalibrationView& view);

}  // namespace colorscan::core
