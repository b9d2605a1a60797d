#pragma once
// The laser plane calibration wizard's engine (no Qt):
//
//   kReadyToSweep --Sweep()--> kSwept --Sweep()--> kSwept   (the target moved: one more placement)
//   kSwept --Fit()--> kReviewFit --Save()--> kSaved
//   kReviewFit --Resweep()--> kReadyToSweep
//
// The camera must be calibrated already. Each Sweep() first takes a picture of the target
// (laser off) and measures its pose from the pits, so the engineer may put the target
// anywhere in view between sweeps: a step's lines from several placements fix its plane even
// where its line crosses only one plate at each placement. The review shows each step's plane
// and residual and which model (per-step or rotating) predicts held-out steps better.

#include <string>
#include <vector>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/filter_shift.h"
#include "core/calibration/calibration.h"
#include "core/calibration/laser_plane_calibration.h"
#include "core/calibration/pit_detection.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

enum class LaserWizardState { kReadyToSweep, kSwept, kReviewFit, kSaved };
const char* ToString(LaserWizardState state);

struct LaserWizardOptions {
  core::TwoPlaneTarget target;
  core::PitDetectionOptions detection;
  LaserSweepOptions sweep;
  // At the first placement, measure the closed filter's image shift (filter_shift.h) before
  // the sweep; off keeps the calibration's shift as given (zero for a camera-only file).
  bool measure_filter_shift = true;
  FilterShiftOptions filter_shift;
};

class LaserWizard {
 public:
  // `calibration` holds the camera part (its laser part, if any, is replaced on Save()).
  LaserWizard(hw::Rig& rig, core::Calibration calibration, LaserWizardOptions options);

  LaserWizardState state() const { return state_; }
  // kReadyToSweep or kSwept -> kSwept: one more placement (or stays when cancelled; returns
  // false then, that placement's steps dropped). Throws RuntimeError naming the reason when
  // the target's pits are not detected (move it, then sweep again).
  bool Sweep(core::Progress& progress);
  // kSwept -> kReviewFit. Throws RuntimeError when too few steps crossed both target planes.
  const core::LaserPlaneCalibrationResult& Fit();
  void Resweep();
  // kReviewFit -> kSaved: the camera and laser calibration, written to `path` when not empty.
  core::Calibration Save(const std::string& path);

  const std::vector<core::TargetLaserPoints>& sweep() const { return sweep_; }
  const std::vector<TargetPose>& placements() const { return placements_; }  // as measured
  const core::LaserPlaneCalibrationResult& result() const { return result_; }
  // The filter shift measured at the first placement (pits 0 when not measured).
  const FilterShiftMeasurement& filter_shift() const { return filter_shift_; }

 private:
  void Expect(LaserWizardState state, const char* action) const;
  TargetPose MeasurePlacement();  // a target picture, its pits, the target's pose (and the filter shift, first)

  hw::Rig& rig_;
  core::Calibration calibration_;
  LaserWizardOptions options_;
  LaserWizardState state_ = LaserWizardState::kReadyToSweep;
  std::vector<core::TargetLaserPoints> sweep_;
  std::vector<TargetPose> placements_;
  core::LaserPlaneCalibrationResult result_;
  FilterShiftMeasurement filter_shift_;
};

}  // namespace colorscan::app
