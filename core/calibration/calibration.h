#pragma once
// The calibrated scanner: the camera (the paper's Eq. (1) plus lens distortion), the laser
// planes of the sweep (Eq. (2)), and the color response used to turn camera values into sRGB.
// File format: docs CLI.md, "Calibration"; read and written by calibration_file.h.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/calibration/turntable_axis.h"
#include "core/camera/camera_model.h"

namespace colorscan::core {

// The laser plane turned about a fixed axis: plane(step) is plane_at_zero rotated about the
// axis by step * step_deg (steps are absolute stepper positions). Serves steps that were never
// calibrated one by one.
struct RotatingPlaneModel {
  Eigen::Vector3d axis_point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_dir = Eigen::Vector3d::UnitZ();  // unit
  Eigen::Vector4d plane_at_zero = Eigen::Vector4d(1, 0, 0, 0);  // (a, b, c, d), unit normal
  double step_deg = 0;
  int first_step = 0;  // first step of the sweep the model was fitted on
  // The stepper's repeating microstep angle error (0 microsteps: none). A driver's error
  // repeats with the electrical cycle (4 full steps) and with each full step; the model holds
  // the 1st and 2nd harmonic of both: angle(k) = k * step_deg + sum_h c_h cos(2 pi k / P_h) +
  // s_h sin(2 pi k / P_h), periods P = 4m, 2m, m, m/2 microsteps (m per full step), terms
  // (c_h, s_h) in degrees, in that order.
  int microsteps_per_full_step = 0;
  std::array<double, 8> microstep_terms_deg{};

  // The angle of the plane at `step` from plane_at_zero, in degrees.
  double AngleDegAtStep(int step) const;
  Eigen::Vector4d PlaneAtStep(int step) const;
};
// The periods (microsteps) of the four microstep harmonics for m microsteps per full step.
std::array<double, 4> MicrostepPeriods(int microsteps_per_full_step);

struct LaserCalibration {
  // One plane (a, b, c, d) per step, a*x + b*y + c*z + d = 0 in the world frame, unit normal,
  // d in mm; planes[i] belongs to stepper step first_step + i.
  std::vector<Eigen::Vector4d> planes;
  int first_step = 0;
  double rms_mm = 0;  // plane fit residual, lower is better
  std::optional<RotatingPlaneModel> rotating;

  // The plane of a step: the per-step plane when there is one, else the rotating model's.
  std::optional<Eigen::Vector4d> PlaneAtStep(int step) const;
  // True before the laser is calibrated (a camera-only calibration file).
  bool empty() const { return planes.empty() && !rotating; }
};

// Camera values to linear reflectance: (value - black_dn) / (white_dn - black_dn) per channel,
// as measured on a white reference with the color picture's exposure.
// Then, when a color chart was measured (app/calibration/color_calibration.h), the color
// correction matrix: linear sRGB = ccm * white-balanced camera values; its rows sum to 1, so a
// neutral the white balance made neutral stays neutral. Identity without a chart.
struct ColorResponse {
  double black_dn = 0;
  Eigen::Vector3d white_dn = Eigen::Vector3d::Constant(255);
  Eigen::Matrix3d ccm = Eigen::Matrix3d::Identity();
};

struct Calibration {
  CameraIntrinsics camera;
  Eigen::Isometry3d camera_from_world = Eigen::Isometry3d::Identity();
  double camera_rms_px = 0;  // reprojection error, lower is better
  LaserCalibration laser;
  ColorResponse color;
  // How far the closed laser filter's glass shifts the laser pictures against the filter-open
  // pictures (color and target), in pixels: a laser picture's pixel p saw what the open camera
  // sees at p - filter_shift_px. Triangulation and coloring undo it.
  Eigen::Vector2d filter_shift_px = Eigen::Vector2d::Zero();
  // Where a turntable is fitted and calibrated: its axis (version 3, `calibrate turntable`).
  std::optional<TurntableAxis> turntable;

  // M = K [R | t] of the paper's Eq. (1): lambda (u, v, 1)^T = M (x_w, y_w, z_w, 1)^T, for
  // undistorted pixels.
  Eigen::Matrix<double, 3, 4> ProjectionMatrix() const;
};

}  // namespace colorscan::core
