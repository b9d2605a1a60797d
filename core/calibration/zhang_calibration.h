#pragma once
// Camera calibration from views of a planar board, by Zhang's method ("A flexible new
// technique for camera calibration", 2000), written out:
//  1. per view the homography H between the board (z = 0) and the picture, by the normalized
//     DLT (Hartley's normalization of both point sets, SVD of the 2n x 9 system);
//  2. the intrinsics in closed form from B = K^-T K^-1: each H = [h1 h2 h3] gives
//     h1^T B h2 = 0 and h1^T B h1 = h2^T B h2 (Zhang's Eq. (3)-(4), the v_ij b = 0 rows), plus a
//     zero skew row, solved by SVD; K follows from B (Zhang's appendix B);
//  3. per view the pose: r1 = l K^-1 h1, r2 = l K^-1 h2, r3 = r1 x r2, t = l K^-1 h3, with R
//     made a rotation by SVD;
//  4. the nonlinear refinement with distortion (k1 k2 p1 p2 k3) over all views
//     (camera_refinement.h), and the report of camera_calibration.h (RMS, per-view and
//     per-point residuals, standard deviations, coverage, bad views flagged by name).
// View 0 is the reference: camera_from_world is the board's pose in view 0.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/calibration/camera_calibration.h"

namespace colorscan::core {

// Board points (x, y, 0) in mm to pixels, normalized so that H(2, 2) = 1. Needs >= 4 points not
// on one line; throws InputError otherwise.
Eigen::Matrix3d EstimateHomography(const std::vector<Eigen::Vector3d>& x_in_target_mm,
                                   const std::vector<Eigen::Vector2d>& pixels);

// K (zero skew) from >= 2 homographies; `width_px`, `height_px` condition the system. Throws
// InputError when the views do not determine K (e.g. all boards parallel).
Eigen::Matrix3d IntrinsicsFromHomographies(const std::vector<Eigen::Matrix3d>& homographies, int width_px,
                                           int height_px);

// The board's pose from its homography, with the board in front of the camera.
Eigen::Isometry3d PoseFromHomography(const Eigen::Matrix3d& k, const Eigen::Matrix3d& homography);

// The whole calibration from >= 2 views whose points all have z = 0 (3 or more, tilted
// differently, recommended). Throws InputError for bad options or views, RuntimeError when
// the refinement fails. linear_rms_px is the closed form's RMS (no distortion), linear_m
// view 0's K [r1 r2 t] padded with a zero column for z.
CameraCalibrationResult CalibratePlanarCamera(const std::vector<CalibrationView>& views,
                                              const CameraCalibrationOptions& options);

}  // namespace colorscan::core
