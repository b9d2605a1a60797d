#include "app/calibration/sim_calibration.h"

#include "app/calibration/camera_wizard.h"
#include "app/calibration/laser_wizard.h"
#include "app/calibration/sim_target_views.h"
#include "core/common/errors.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

hw::sim::SimWorld& World(hw::Rig& rig) {
  if (!rig.simulation) throw core::InputError("this calibration run needs a simulated rig (--rig sim or sim:ideal)");
  return *rig.simulation;
}

// Takes the target away whichever way the scope ends.
class TargetAway {
 public:
  explicit TargetAway(hw::sim::SimWorld& world) : world_(world) {}
  ~TargetAway() { world_.ShowTarget(std::nullopt); }
  TargetAway(const TargetAway&) = delete;
  TargetAway& operator=(const TargetAway&) = delete;

 private:
  hw::sim::SimWorld& world_;
};

}  // namespace

core::CameraCalibrationResult CalibrateCameraOnSim(hw::Rig& rig, const SimCalibrationOptions& options,
                                                   core::Calibration* calibration) {
  hw::sim::SimWorld& world = World(rig);
  TargetAway away(world);
  CameraWizardOptions wizard_options;
  wizard_options.target = options.target;
  CameraWizard wizard(rig, wizard_options);
  // The engineer's view of where the camera looks; the calibration itself never reads it.
  const auto placements =
      SimCameraViewPlacements(options.target, world.true_calibration().camera_from_world, options.camera_views);
  for (std::size_t i = 0; i < placements.size(); ++i) {
    world.ShowTarget(placements[i]);
    const CapturedView& view = wizard.Capture("view " + std::to_string(i + 1));
    if (!view.detection.accepted) throw core::RuntimeError(view.name + " was refused: " + view.detection.reason);
    wizard.Accept();
  }
  const core::CameraCalibrationResult result = wizard.Compute();
  *calibration = wizard.Save("");
  return result;
}

bool CalibrateLaserOnSim(hw::Rig& rig, const SimCalibrationOptions& options, core::Progress& progress,
                         core::Calibration* calibration, core::LaserPlaneCalibrationResult* result) {
  hw::sim::SimWorld& world = World(rig);
  TargetAway away(world);
  LaserWizardOptions wizard_options;
  wizard_options.target = options.target;
  wizard_options.sweep.step_stride = options.laser_step_stride;
  LaserWizard wizard(rig, *calibration, wizard_options);
  // The engineer's view of where the camera looks; the calibration measures each placement.
  for (const auto& placement :
       SimLaserPlacements(options.target, world.true_calibration().camera_from_world, options.laser_placements)) {
    world.ShowTarget(placement);
    if (!wizard.Sweep(progress)) return false;
  }
  *result = wizard.Fit();
  *calibration = wizard.Save("");
  return true;
}

}  // namespace colorscan::app
