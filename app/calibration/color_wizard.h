#pragma once
// The color chart wizard's engine (no Qt; the GUI's colour page and `calibrate color` drive it):
//
//   kPlaceChart --Capture(rig) or Load(picture)--> kReviewCapture --Accept()--> kAccepted --Save()--> kSaved
//                                                  kReviewCapture --Retake()--> kPlaceChart
//
// A capture whose chart was not found (or too few of its patches measured) is refused with the
// reason and cannot be accepted: the engineer moves the chart (or uncovers it) and retakes. An
// accepted capture's white balance and color matrix replace the calibration's color part; the
// geometry is kept as it was. Its own engine, not a step of the laser wizard: the chart needs
// neither the target nor the laser, works on a camera-only calibration, and is retaken on its
// own when the light changes.

#include <chrono>
#include <string>
#include <vector>

#include "app/calibration/color_calibration.h"
#include "core/calibration/calibration.h"
#include "core/calibration/color_chart.h"
#include "core/image/image.h"
#include "hardware/rig.h"

namespace colorscan::app {

enum class ColorWizardState { kPlaceChart, kReviewCapture, kAccepted, kSaved };
const char* ToString(ColorWizardState state);

struct ColorWizardOptions {
  ColorCalibrationOptions calibration;
};

// One picture of the chart and what was found in it.
struct ColorCapture {
  std::string source;   // "camera picture N" or the photograph's path
  core::Image8 rgb;     // the picture, demosaiced (RGB)
  bool accepted = false;
  std::string reason;   // when refused: why
  ColorCalibrationResult result;  // detection always; the fit when accepted
  // Per patch measured (chart order, as result.fit.patches, which holds the error after the
  // fit): the error through the calibration's color response as it was, i.e. what the rig's
  // pictures get before this chart.
  std::vector<core::PatchError> before;
};

class ColorWizard {
 public:
  // `calibration` keeps its geometry; its black level is used, its color part replaced on Save().
  ColorWizard(core::Calibration calibration, core::ColorChart chart, ColorWizardOptions options = {});

  ColorWizardState state() const { return state_; }
  const core::ColorChart& chart() const { return chart_; }
  // kPlaceChart -> kReviewCapture: one picture through the rig's camera (laser off, filter
  // open), the chart held in view by the engineer (or the simulator).
  const ColorCapture& Capture(hw::Rig& rig);
  // kPlaceChart -> kReviewCapture: a photograph of the chart; `source` names it in messages.
  const ColorCapture& Load(const core::Image8& picture, core::PixelFormat format, const std::string& source);
  // kReviewCapture -> kAccepted. Throws InputError naming the reason when the capture was refused.
  void Accept();
  // kReviewCapture -> kPlaceChart: the capture is dropped.
  void Retake();
  // kAccepted -> kSaved: the calibration with the chart's color part, written to `path` when
  // it is not empty.
  core::Calibration Save(const std::string& path);
  const ColorCapture& capture() const { return capture_; }

 private:
  void Expect(ColorWizardState state, const char* action) const;

  core::Calibration calibration_;
  core::ColorChart chart_;
  ColorWizardOptions options_;
  ColorWizardState state_ = ColorWizardState::kPlaceChart;
  int pictures_taken_ = 0;
  ColorCapture capture_;
};

}  // namespace colorscan::app
