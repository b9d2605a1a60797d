#include "app/calibration/laser_wizard.h"

#include "app/calibration/camera_wizard.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/camera_calibration.h"
#include "core/common/errors.h"

namespace colorscan::app {

const char* ToString(LaserWizardState state) {
  switch (state) {
    case LaserWizardState::kReadyToSweep: return "ready to sweep";
    case LaserWizardState::kSwept: return "swept";
    case LaserWizardState::kReviewFit: return "review the fit";
    case LaserWizardState::kSaved: return "saved";
  }
  return "?";
}

LaserWizard::LaserWizard(hw::Rig& rig, core::Calibration calibration, LaserWizardOptions options)
    : rig_(rig), calibration_(std::move(calibration)), options_(std::move(options)) {
  if (const std::string problem = options_.target.Validate(); !problem.empty())
    throw core::InputError("laser wizard: target " + problem);
  if (const std::string problem = options_.sweep.planes.Validate(); !problem.empty())
    throw core::InputError("laser wizard: " + problem);
  if (calibration_.camera.width_px != rig_.camera->WidthPx() || calibration_.camera.height_px != rig_.camera->HeightPx())
    throw core::InputError("laser wizard: the camera calibration is for a " + std::to_string(calibration_.camera.width_px) +
                           "x" + std::to_string(calibration_.camera.height_px) + " camera, the rig's is " +
                           std::to_string(rig_.camera->WidthPx()) + "x" + std::to_string(rig_.camera->HeightPx()));
}

void LaserWizard::Expect(LaserWizardState state, const char* action) const {
  if (state_ != state)
    throw core::InputError(std::string("laser wizard: ") + action + " is possible only at the step '" +
                           ToString(state) + "' (the wizard is at '" + ToString(state_) + "')");
}

TargetPose LaserWizard::MeasurePlacement() {
  const hw::Picture picture = CaptureTargetPicture(rig_, options_.sweep.grab_timeout);
  const core::PitDetection detection =
      core::DetectTwoPlaneTarget(picture.image, picture.format, options_.target, options_.detection);
  const std::string name = "placement " + std::to_string(placements_.size() + 1);
  if (!detection.accepted) throw core::RuntimeError("laser wizard: " + name + ": " + detection.reason);
  // The sweep's laser points need the shift, so it is measured before the first sweep.
  if (placements_.empty() && options_.measure_filter_shift) {
    filter_shift_ = MeasureFilterShift(rig_, options_.target, picture, detection, options_.filter_shift);
    calibration_.filter_shift_px = filter_shift_.shift_px;
  }
  const Eigen::Isometry3d camera_from_target =
      core::EstimateTargetPose(calibration_.camera, ToCalibrationView(name, detection, options_.target));
  TargetPose pose;
  pose.world_from_target = calibration_.camera_from_world.inverse() * camera_from_target;
  pose.placement = int(placements_.size());
  return pose;
}

bool LaserWizard::Sweep(core::Progress& progress) {
  if (state_ != LaserWizardState::kSwept) Expect(LaserWizardState::kReadyToSweep, "Sweep()");
  const TargetPose pose = MeasurePlacement();
  bool cancelled = false;
  auto steps = SweepOverTarget(rig_, calibration_, options_.target, pose, options_.sweep, progress, &cancelled);
  if (cancelled) return false;
  sweep_.insert(sweep_.end(), steps.begin(), steps.end());
  placements_.push_back(pose);
  state_ = LaserWizardState::kSwept;
  return true;
}

const core::LaserPlaneCalibrationResult& LaserWizard::Fit() {
  Expect(LaserWizardState::kSwept, "Fit()");
  result_ = core::CalibrateLaserPlanes(sweep_, options_.sweep.planes);
  state_ = LaserWizardState::kReviewFit;
  return result_;
}

void LaserWizard::Resweep() {
  Expect(LaserWizardState::kReviewFit, "Resweep()");
  sweep_.clear();
  placements_.clear();
  state_ = LaserWizardState::kReadyToSweep;
}

core::Calibration LaserWizard::Save(const std::string& path) {
  Expect(LaserWizardState::kReviewFit, "Save()");
  core::Calibration calibration = calibration_;
  calibration.laser = result_.laser;
  if (!path.empty()) core::WriteCalibration(path, calibration);
  state_ = LaserWizardState::kSaved;
  return calibration;
}

}  // namespace colorscan::app
