#pragma once
// The camera calibration wizard's engine (no Qt; the GUI puts pages on it, the CLI drives it):
//
//   kPlaceTarget --Capture()--> kReviewView --Accept()--> kPlaceTarget   (the view is kept)
//                                           --Retake()--> kPlaceTarget   (the view is dropped)
//   kPlaceTarget --Compute()--> kReviewResult --Save()--> kSaved
//   kReviewResult --RetakeView(i)--> kPlaceTarget   (a flagged view is dropped, take another)
//
// A view whose detection was refused cannot be accepted: the reason is shown, the engineer
// moves the target and retakes. The first accepted view is the reference: the world frame is
// the target's frame there, so leave the target in that place for the laser wizard.

#include <chrono>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/camera_calibration.h"
#include "core/calibration/pit_detection.h"
#include "core/calibration/two_plane_target.h"
#include "hardware/rig.h"

namespace colorscan::app {

enum class CameraWizardState { kPlaceTarget, kReviewView, kReviewResult, kSaved };
const char* ToString(CameraWizardState state);

struct CameraWizardOptions {
  core::TwoPlaneTarget target;
  core::PitDetectionOptions detection;
  core::CameraCalibrationOptions calibration;  // the picture size is taken from the camera
  int min_views = 1;                           // views needed before Compute() (>= 1)
  std::chrono::milliseconds grab_timeout{2000};
};

struct CapturedView {
  std::string name;
  hw::Picture picture;
  core::PitDetection detection;
  double coverage_with_view = 0;  // image coverage of the accepted views plus this one, 0..1
};

class CameraWizard {
 public:
  CameraWizard(hw::Rig& rig, CameraWizardOptions options);

  CameraWizardState state() const { return state_; }
  const std::vector<CapturedView>& accepted_views() const { return accepted_; }
  double coverage() const;  // of the accepted views, 0..1

  // kPlaceTarget -> kReviewView: a picture (laser off, filter open) and its detection.
  const CapturedView& Capture(const std::string& name);
  // kReviewView -> kPlaceTarget. Accept() throws InputError when the detection was refused.
  void Accept();
  void Retake();
  // kPlaceTarget -> kReviewResult. Throws InputError with fewer than min_views views.
  const core::CameraCalibrationResult& Compute();
  // kReviewResult -> kPlaceTarget: drops accepted view `index` (e.g. a flagged one).
  void RetakeView(std::size_t index);
  // kReviewResult -> kSaved: the calibration (camera only, the laser comes from the laser
  // wizard); written to `path` when it is not empty.
  core::Calibration Save(const std::string& path);
  const core::CameraCalibrationResult& result() const { return result_; }

 private:
  void Expect(CameraWizardState state, const char* action) const;
  std::vector<core::CalibrationView> Views() const;

  hw::Rig& rig_;
  CameraWizardOptions options_;
  CameraWizardState state_ = CameraWizardState::kPlaceTarget;
  std::vector<CapturedView> accepted_;
  CapturedView pending_;
  core::CameraCalibrationResult result_;
};

// The calibration view of a detection: pit centres and their 3D points, circle normals for the
// perspective-bias correction.
core::CalibrationView ToCalibrationView(const std::string& name, const core::PitDetection& detection,
                                        const core::TwoPlaneTarget& target);

}  // namespace colorscan::app
