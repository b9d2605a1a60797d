#pragma once
// Laser plane calibration (the paper's section 4.2, Fig. 5, and beyond). With the camera
// calibrated (world = the two-plane target's frame), every laser pixel of step k is a ray that
// meets a known target plane: plane A (y = 0) or plane B (x = 0). Where step k's line crosses
// both planes (the two lines meet at the target's edge), its points are not collinear and a
// total-least-squares plane fit gives (a_k, b_k, c_k, d_k) and its residual. Beyond the paper,
// the rotating model (rotating_plane_fit.h) is fitted to the points of all steps; it is
// chosen over the per-step planes when it predicts held-out steps better, and it always serves
// the steps no plane was fitted for.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/calibration/rotating_plane_fit.h"
#include "core/calibration/two_plane_target.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {

struct LaserPlaneCalibrationOptions {
  double edge_margin_mm = 1.5;        // points this close to the target's edges are left out (>= 0)
  // Points this close to a pit's rim are left out (>= 0): where a pit cuts the laser line its
  // profile is lopsided and the line centre shifts (by up to a pixel).
  double pit_margin_mm = 1.0;
  int min_points_per_plane = 40;      // a step crosses both planes when each holds this many points (>= 3)
  double min_span_mm = 8;             // ... spread this far along the line (> 0)
  double max_point_residual_mm = 0.3; // after a first fit, points farther from the plane are dropped (> 0)
  int holdout_every = 3;              // every Nth crossing step is held out to choose the model (>= 2)
  std::string Validate() const;
};

// The laser points of one step on the target, in world (= target) coordinates.
struct TargetLaserPoints {
  int step = 0;
  std::vector<Eigen::Vector3d> on_a_mm, on_b_mm;
};

// Section 4.2: each line sample's ray meets plane A or plane B of the target (the one within
// the plate that the camera sees). Samples near an edge or a pit are left out.
TargetLaserPoints LaserPointsOnTarget(const Calibration& camera, const TwoPlaneTarget& target, int step,
                                      const std::vector<LineSample>& samples,
                                      const LaserPlaneCalibrationOptions& options = {});

struct StepPlane {
  int step = 0;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // unit normal, d in mm
  double rms_mm = 0;                                // TLS residual, lower is better
  int points_a = 0, points_b = 0;
};

struct LaserPlaneCalibrationResult {
  LaserCalibration laser;                 // what the calibration file stores
  std::vector<StepPlane> per_step;        // steps whose line crossed both planes
  double rotating_rms_mm = 0;             // all points to the rotating model, lower is better
  double holdout_per_step_mm = 0;         // held-out steps, predicted from their neighbours' planes
  double holdout_rotating_mm = 0;         // held-out steps, predicted by a model fitted without them
  std::string chosen;                     // "per-step" or "rotating"
  std::string message;
};

// Fits the planes. Throws InputError for bad options, RuntimeError when fewer than two steps
// crossed both target planes (nothing to fit the sweep from).
LaserPlaneCalibrationResult CalibrateLaserPlanes(const std::vector<TargetLaserPoints>& steps,
                                                 const LaserPlaneCalibrationOptions& options = {});

// Total least squares: the plane through the centroid normal to the direction of least
// spread. Returns the RMS distance of the points in *rms_mm.
Eigen::Vector4d FitPlaneTls(const std::vector<Eigen::Vector3d>& points, double* rms_mm);

}  // namespace colorscan::core
