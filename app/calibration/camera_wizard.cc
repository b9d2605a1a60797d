#include "app/calibration/camera_wizard.h"

#include "app/calibration/calibration_capture.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/target_color.h"
#include "core/common/errors.h"

namespace colorscan::app {

const char* ToString(CameraWizardState state) {
  switch (state) {
    case CameraWizardState::kPlaceTarget: return "place the target";
    case CameraWizardState::kReviewView: return "review the view";
    case CameraWizardState::kReviewResult: return "review the result";
    case CameraWizardState::kSaved: return "saved";
  }
  return "?";
}

core::CalibrationView ToCalibrationView(const std::string& name, const core::PitDetection& detection,
                                        const core::TwoPlaneTarget& target) {
  core::CalibrationView view;
  view.name = name;
  view.circle_radius_mm = target.pit_diameter_mm / 2;
  for (const auto& pit : detection.pits) {
    view.x_in_target_mm.push_back(pit.x_in_target_mm);
    view.pixels.push_back(pit.pixel);
    view.circle_normals.push_back(pit.plane == core::TargetPlane::kA ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX());
  }
  return view;
}

CameraWizard::CameraWizard(hw::Rig& rig, CameraWizardOptions options) : rig_(rig), options_(std::move(options)) {
  if (const std::string problem = options_.target.Validate(); !problem.empty())
    throw core::InputError("camera wizard: target " + problem);
  if (options_.min_views < 1) throw core::InputError("camera wizard: min_views must be at least 1");
  options_.calibration.width_px = rig_.camera->WidthPx();
  options_.calibration.height_px = rig_.camera->HeightPx();
}

void CameraWizard::Expect(CameraWizardState state, const char* action) const {
  if (state_ != state)
    throw core::InputError(std::string("camera wizard: ") + action + " is possible only at the step '" +
                           ToString(state) + "' (the wizard is at '" + ToString(state_) + "')");
}

std::vector<core::CalibrationView> CameraWizard::Views() const {
  std::vector<core::CalibrationView> views;
  for (const auto& v : accepted_) views.push_back(ToCalibrationView(v.name, v.detection, options_.target));
  return views;
}

double CameraWizard::coverage() const {
  return accepted_.empty() ? 0 : core::ImageCoverage(Views(), options_.calibration);
}

const CapturedView& CameraWizard::Capture(const std::string& name) {
  Expect(CameraWizardState::kPlaceTarget, "Capture()");
  pending_ = CapturedView{};
  pending_.name = name;
  pending_.picture = CaptureTargetPicture(rig_, options_.grab_timeout);
  pending_.detection = core::DetectTwoPlaneTarget(pending_.picture.image, pending_.picture.format, options_.target,
                                                  options_.detection);
  accepted_.push_back(pending_);
  pending_.coverage_with_view = coverage();
  accepted_.pop_back();
  state_ = CameraWizardState::kReviewView;
  return pending_;
}

void CameraWizard::Accept() {
  Expect(CameraWizardState::kReviewView, "Accept()");
  if (!pending_.detection.accepted)
    throw core::InputError("camera wizard: " + pending_.name + " cannot be accepted: " + pending_.detection.reason);
  accepted_.push_back(std::move(pending_));
  state_ = CameraWizardState::kPlaceTarget;
}

void CameraWizard::Retake() {
  Expect(CameraWizardState::kReviewView, "Retake()");
  pending_ = CapturedView{};
  state_ = CameraWizardState::kPlaceTarget;
}

const core::CameraCalibrationResult& CameraWizard::Compute() {
  Expect(CameraWizardState::kPlaceTarget, "Compute()");
  if (int(accepted_.size()) < options_.min_views)
    throw core::InputError("camera wizard: " + std::to_string(accepted_.size()) + " view(s) accepted, " +
                           std::to_string(options_.min_views) + " needed");
  result_ = core::CalibrateCamera(Views(), options_.calibration);
  state_ = CameraWizardState::kReviewResult;
  return result_;
}

void CameraWizard::RetakeView(std::size_t index) {
  Expect(CameraWizardState::kReviewResult, "RetakeView()");
  if (index >= accepted_.size()) throw core::InputError("camera wizard: there is no view " + std::to_string(index));
  accepted_.erase(accepted_.begin() + std::ptrdiff_t(index));
  state_ = CameraWizardState::kPlaceTarget;
}

core::Calibration CameraWizard::Save(const std::string& path) {
  Expect(CameraWizardState::kReviewResult, "Save()");
  core::Calibration calibration;
  calibration.camera = result_.camera;
  calibration.camera_from_world = result_.camera_from_world;
  calibration.camera_rms_px = result_.rms_px;
  // The white balance from the reference view's plate and pits.
  calibration.color = core::MeasureColorResponse(accepted_[0].picture.image, accepted_[0].picture.format,
                                                 accepted_[0].detection, options_.target);
  if (!path.empty()) core::WriteCalibration(path, calibration);
  state_ = CameraWizardState::kSaved;
  return calibration;
}

}  // namespace colorscan::app
