#pragma once
// Calibrating a turntable's axis (issue 3 item 8, docs/calibration.md "Turntable axis"): the
// two-plane target stands on the platter; the turntable turns it to a few angles about step 0,
// then to the same angles one full turn later (which pins down the angle per step over a
// whole turn); each view's pose comes from PnP with the calibrated camera, and
// core::FitTurntableAxis fits the axis over all views at once. Laser off, filter open for
// every picture (CaptureTargetPicture); the platter goes back to step 0 at the end.

#include <chrono>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/pit_detection.h"
#include "core/calibration/turntable_fit.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct TurntableCalibrationOptions {
  core::TwoPlaneTarget target;          // the drone by default
  core::PitDetectionOptions detection;
  int views_per_turn = 5;               // views about step 0 (both planes stay in view over about +-25 degrees)
  int view_spacing_steps = 0;           // between views; 0: half the turntable's steps per frame
  bool second_turn = true;              // the same views again one full turn later
  core::TurntableFitOptions fit;
  std::chrono::milliseconds grab_timeout{2000};
  std::string Validate() const;         // "" when valid, else names the bad field
};

struct TurntableCalibrationResult {
  core::TurntableFitResult fit;
  std::vector<core::TurntableView> views;
};

// Throws core::InputError for a rig without a turntable or bad options, core::RuntimeError
// when a view's target is not detected (naming the view) or a view does not fit the axis.
TurntableCalibrationResult CalibrateTurntable(hw::Rig& rig, const core::Calibration& calibration,
                                              const TurntableCalibrationOptions& options, core::Progress& progress);

// The same on a simulated rig: the simulator puts the target on the platter at the home place
// (as the engineer would) and takes it away afterwards.
TurntableCalibrationResult CalibrateTurntableOnSim(hw::Rig& rig, const core::Calibration& calibration,
                                                   const TurntableCalibrationOptions& options, core::Progress& progress);

// The printed report: the axis, the angle per step, residuals and standard deviations, per view.
std::string TurntableCalibrationReport(const TurntableCalibrationResult& result);

}  // namespace colorscan::app
