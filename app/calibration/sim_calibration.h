#pragma once
// Both wizards walked on a simulated rig, with the simulator standing in for the engineer's
// hands (it places the target for each camera view, then at several places for the laser
// sweeps, the home place first). Used by `calibrate --rig sim...`, by the demo and by the tests. The
// target is taken away again at the end, so the rig shows its object.

#include "core/calibration/calibration.h"
#include "core/calibration/camera_calibration.h"
#include "core/calibration/laser_plane_calibration.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct SimCalibrationOptions {
  core::TwoPlaneTarget target;
  int camera_views = 9;     // 1..12 target placements
  int laser_step_stride = 1;  // every Nth step of the sweep over the target (>= 1)
  int laser_placements = 3;   // 1..5 target placements swept by the laser
};

// The camera wizard over `camera_views` placements. Throws core::InputError for a rig that is
// not simulated, core::RuntimeError when a view is refused or the calibration fails.
core::CameraCalibrationResult CalibrateCameraOnSim(hw::Rig& rig, const SimCalibrationOptions& options,
                                                   core::Calibration* calibration);

// The laser wizard with the target at `laser_placements` places (SimLaserPlacements);
// `calibration` holds the camera part and receives the laser part. Returns false when
// cancelled.
bool CalibrateLaserOnSim(hw::Rig& rig, const SimCalibrationOptions& options, core::Progress& progress,
                         core::Calibration* calibration, core::LaserPlaneCalibrationResult* result);

}  // namespace colorscan::app
