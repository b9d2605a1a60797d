#pragma once
// Laser plane calibration (the paper's section 4.2, Fig. 5, and beyond). With the camera
// calibrated and the target's pose known (measured from its pits), every laser pixel of step k
// is a ray that meets a known target plane: plane A (y = 0) or plane B (x = 0). Where step k's
// line crosses both planes (the two lines meet at the target's edge), its points are not
// collinear and a total-least-squares plane fit gives (a_k, b_k, c_k, d_k) and its residual.
// Beyond the paper, the target is swept at several placements: a step's lines on the plates of
// all placements, in world coordinates, fix its plane too when they are not collinear, so
// every step whose line met the target twice gets a plane of its own. Also beyond the paper,
// the rotating model (rotating_plane_fit.h) is fitted to the points of all steps; it is
// chosen over the per-step planes when it predicts held-out steps better, and it always serves
// the steps no plane was fitted for.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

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
  int min_points_per_plane = 40;      // a line counts when it holds this many points (>= 3) ...
  double min_span_mm = 8;             // ... spread this far along the line (> 0)
  // A step's lines fix its plane when their points spread this far (RMS) across the main
  // line direction, within the plane (> 0): two lines crossing at the edge, or lines of two
  // placements lying apart.
  double min_cross_spread_mm = 10;
  double max_point_residual_mm = 0.3; // after a first fit, points farther from the plane are dropped (> 0)
  int holdout_every = 3;              // every Nth crossing step is held out to choose the model (>= 2)
  // The stepper driver's microsteps per full step: the rotating model fits the repeating
  // microstep angle error over them (calibration.h) when the swept steps lie less than a
  // quarter of a full step apart (else its shortest harmonic aliases); 0 fits none (2..256 or 0).
  int microsteps_per_full_step = 16;
  std::string Validate() const;
};

// The laser points of one step on the target at one placement, in world coordinates.
struct TargetLaserPoints {
  int step = 0;
  int placement = 0;  // which target placement of the sweep (0 = the first)
  std::vector<Eigen::Vector3d> on_a_mm, on_b_mm;
};

// Section 4.2: each line sample's ray meets plane A or plane B of the target (the one within
// the plate that the camera sees), the target standing at `world_from_target` (identity at
// the camera calibration's reference view). Samples near an edge or a pit are left out.
TargetLaserPoints LaserPointsOnTarget(const Calibration& camera, const Eigen::Isometry3d& world_from_target,
                                      const TwoPlaneTarget& target, int step, const std::vector<LineSample>& samples,
                                      const LaserPlaneCalibrationOptions& options = {});

struct StepPlane {
  int step = 0;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // unit normal, d in mm
  double rms_mm = 0;                                // TLS residual, lower is better
  int points_a = 0, points_b = 0;                   // over all placements
  int lines = 0;                                    // plate lines (plate x placement) used
  bool crosses_both = false;                        // at one placement, the line crossed both plates
};

struct LaserPlaneCalibrationResult {
  LaserCalibration laser;                 // what the calibration file stores
  std::vector<StepPlane> per_step;        // steps whose lines fix a plane
  double rotating_rms_mm = 0;             // all points to the rotating model, lower is better
  double holdout_per_step_mm = 0;         // held-out steps, predicted from their neighbours' planes
  double holdout_rotating_mm = 0;         // held-out steps, predicted by a model fitted without them
  std::string chosen;                     // "per-step" or "rotating"
  std::string message;
};

// Fits the planes (`steps` may hold several entries per step, one per placement). Throws
// InputError for bad options, RuntimeError when fewer than two steps have lines that fix a
// plane (nothing to fit the sweep from).
LaserPlaneCalibrationResult CalibrateLaserPlanes(const std::vector<TargetLaserPoints>& steps,
                                                 const LaserPlaneCalibrationOptions& options = {});

// Total least squares: the plane through the centroid normal to the direction of least
// spread. Returns the RMS distance of the points in *rms_mm.
Eigen::Vector4d FitPlaneTls(const std::vector<Eigen::Vector3d>& points, double* rms_mm);

}  // namespace colorscan::core
