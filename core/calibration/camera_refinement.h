#pragma once
// The nonlinear refinement of a camera calibration, written out (it does not call OpenCV's
// calibrateCamera, so a comparison with calibrateCamera is a real check): Levenberg-Marquardt
// over the intrinsics (fx, fy, cx, cy), the lens distortion (k1, k2, p1, p2, k3) and every
// view's pose, minimizing the sum of squared reprojection errors (Zhang 2000, section 3.2,
// with the Brown-Conrady distortion of core/camera/camera_model.h).

#include <array>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/camera_calibration.h"
#include "core/camera/camera_model.h"

namespace colorscan::core {

struct CameraRefinementOptions {
  int max_iterations = 200;        // (>= 1)
  double relative_tolerance = 1e-12;  // stop when the cost falls by less than this share (> 0)
  bool distortion = true;          // refine k1 k2 p1 p2 k3, else keep them at the start values
  bool fix_k3 = false;             // keep k3 at its start value (a narrow field cannot measure it)
  // Whether intrinsic k (fx fy cx cy k1 k2 p1 p2 k3) is held at its start value.
  bool Fixed(int k) const { return (k >= 4 && !distortion) || (k == 8 && fix_k3); }
};

struct CameraRefinement {
  CameraIntrinsics camera;
  std::vector<Eigen::Isometry3d> camera_from_target;  // per view
  double rms_px = 0;                                   // over all points
  std::array<double, 9> intrinsics_std{};              // fx fy cx cy k1 k2 p1 p2 k3, from the covariance
  int iterations = 0;
};

// Starts from `camera` and `camera_from_target` (one per view). Throws InputError when the
// counts disagree, RuntimeError when the result is not finite.
CameraRefinement RefineCamera(const std::vector<CalibrationView>& views, const CameraIntrinsics& camera,
                              const std::vector<Eigen::Isometry3d>& camera_from_target,
                              const CameraRefinementOptions& options = {});

}  // namespace colorscan::core
