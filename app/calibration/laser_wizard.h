#pragma once
// The laser plane calibration wizard's engine (no Qt):
//
//   kReadyToSweep --Sweep()--> kSwept --Fit()--> kReviewFit --Save()--> kSaved
//   kReviewFit --Resweep()--> kReadyToSweep
//
// The camera must be calibrated already, with the target still where its reference view saw
// it (the world frame). The review shows each crossing step's plane and residual and which
// model (per-step or rotating) predicts held-out steps better.

#include <string>
#include <vector>

#include "app/calibration/calibration_capture.h"
#include "core/calibration/calibration.h"
#include "core/calibration/laser_plane_calibration.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

enum class LaserWizardState { kReadyToSweep, kSwept, kReviewFit, kSaved };
const char* ToString(LaserWizardState state);

struct LaserWizardOptions {
  core::TwoPlaneTarget target;
  LaserSweepOptions sweep;
};

class LaserWizard {
 public:
  // `calibration` holds the camera part (its laser part, if any, is replaced on Save()).
  LaserWizard(hw::Rig& rig, core::Calibration calibration, LaserWizardOptions options);

  LaserWizardState state() const { return state_; }
  // kReadyToSweep -> kSwept (or stays when cancelled; returns false then).
  bool Sweep(core::Progress& progress);
  // kSwept -> kReviewFit. Throws RuntimeError when too few steps crossed both target planes.
  const core::LaserPlaneCalibrationResult& Fit();
  void Resweep();
  // kReviewFit -> kSaved: the camera and laser calibration, written to `path` when not empty.
  core::Calibration Save(const std::string& path);

  const std::vector<core::TargetLaserPoints>& sweep() const { return sweep_; }
  const core::LaserPlaneCalibrationResult& result() const { return result_; }

 private:
  void Expect(LaserWizardState state, const char* action) const;

  hw::Rig& rig_;
  core::Calibration calibration_;
  LaserWizardOptions options_;
  LaserWizardState state_ = LaserWizardState::kReadyToSweep;
  std::vector<core::TargetLaserPoints> sweep_;
  core::LaserPlaneCalibrationResult result_;
};

}  // namespace colorscan::app
