#pragma once
// The turntable's axis from views of a calibration target standing on the platter (issue 3
// item 8): each view's pose by PnP with the calibrated camera, then one least-squares fit over
// all views at once of the axis direction, a point of it, the angle per motor step and the
// target's pose at step 0, minimising the target points' distances between the pose the axis
// predicts for the view's step and the pose PnP measured.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/turntable_axis.h"

namespace colorscan::core {

struct TurntableView {
  std::string name;                              // "view 3 (step 400)" in messages
  int step = 0;                                  // the turntable step commanded for the view
  Eigen::Isometry3d world_from_target = Eigen::Isometry3d::Identity();  // by PnP
  std::vector<Eigen::Vector3d> target_points_mm;  // the target points the pose was measured on
};

struct TurntableFitOptions {
  int max_iterations = 30;
  double min_turn_deg = 10;   // the views must span at least this angle (else the axis is undetermined)
  double max_view_rms_mm = 0.5;  // a view further off than this from the fitted motion is named as bad
};

struct TurntableFitResult {
  TurntableAxis axis;
  Eigen::Isometry3d world_from_target_at_zero = Eigen::Isometry3d::Identity();
  std::vector<double> view_rms_mm;        // per view: its points' RMS distance from the fitted pose
  std::vector<double> view_angle_deg;     // per view: the measured turn from step 0 (degrees)
  std::vector<double> view_angle_residual_deg;  // measured minus fitted turn
  std::string bad_views;                  // names of views above max_view_rms_mm ("" when none)
};

// Throws InputError for fewer than 3 views, views without points, or views that span less
// than min_turn_deg or only one step.
TurntableFitResult FitTurntableAxis(const std::vector<TurntableView>& views, const TurntableFitOptions& options = {});

}  // namespace colorscan::core
