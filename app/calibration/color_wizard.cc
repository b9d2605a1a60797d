#include "app/calibration/color_wizard.h"

#include "app/calibration/calibration_capture.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/color_correction.h"
#include "core/common/errors.h"
#include "core/image/bayer.h"

namespace colorscan::app {

const char* ToString(ColorWizardState state) {
  switch (state) {
    case ColorWizardState::kPlaceChart: return "place the chart";
    case ColorWizardState::kReviewCapture: return "review the capture";
    case ColorWizardState::kAccepted: return "accepted";
    case ColorWizardState::kSaved: return "saved";
  }
  return "?";
}

ColorWizard::ColorWizard(core::Calibration calibration, core::ColorChart chart, ColorWizardOptions options)
    : calibration_(std::move(calibration)), chart_(std::move(chart)), options_(std::move(options)) {}

void ColorWizard::Expect(ColorWizardState state, const char* action) const {
  if (state_ != state)
    throw core::InputError(std::string("color wizard: ") + action + " is possible only at the step '" +
                           ToString(state) + "' (the wizard is at '" + ToString(state_) + "')");
}

const ColorCapture& ColorWizard::Capture(hw::Rig& rig) {
  Expect(ColorWizardState::kPlaceChart, "Capture()");
  const hw::Picture picture = CaptureTargetPicture(rig, options_.calibration.grab_timeout);
  return Load(picture.image, picture.format, "camera picture " + std::to_string(pictures_taken_ + 1));
}

const ColorCapture& ColorWizard::Load(const core::Image8& picture, core::PixelFormat format, const std::string& source) {
  Expect(ColorWizardState::kPlaceChart, "Load()");
  ColorCapture capture;
  capture.source = source;
  capture.rgb = core::ToRgb(picture, format);
  std::string reason;
  capture.result = MeasureColorChart(capture.rgb, chart_, calibration_.color.black_dn, options_.calibration, &reason);
  capture.accepted = reason.empty();
  capture.reason = reason.empty() ? "" : source + ": " + reason;
  if (capture.result.detection.found)
    capture.before = core::PatchErrors(chart_, capture.result.detection.patch_dn, calibration_.color);
  capture_ = std::move(capture);
  ++pictures_taken_;
  state_ = ColorWizardState::kReviewCapture;
  return capture_;
}

void ColorWizard::Accept() {
  Expect(ColorWizardState::kReviewCapture, "Accept()");
  if (!capture_.accepted) throw core::InputError("color wizard: " + capture_.reason + " (retake it)");
  state_ = ColorWizardState::kAccepted;
}

void ColorWizard::Retake() {
  Expect(ColorWizardState::kReviewCapture, "Retake()");
  capture_ = ColorCapture{};
  state_ = ColorWizardState::kPlaceChart;
}

core::Calibration ColorWizard::Save(const std::string& path) {
  Expect(ColorWizardState::kAccepted, "Save()");
  core::Calibration calibration = calibration_;
  calibration.color = capture_.result.fit.response;
  if (!path.empty()) core::WriteCalibration(path, calibration);
  state_ = ColorWizardState::kSaved;
  return calibration;
}

}  // namespace colorscan::app
