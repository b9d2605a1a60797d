#pragma once
// Color calibration on the 24-patch chart: find the chart in a color picture, average its
// patches, fit the white balance and the color-correction matrix (core/calibration/
// color_correction.h) and put them in the calibration, where every color picture of a scan
// goes through them (core/texture/color_mapping.h).

#include <chrono>
#include <string>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/calibration/color_chart.h"
#include "core/calibration/color_chart_detection.h"
#include "core/calibration/color_correction.h"
#include "core/image/image.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_color_chart.h"

namespace colorscan::app {

struct ColorCalibrationOptions {
  core::ColorChartDetectionOptions detection;
  core::ColorFitOptions fit;
  std::chrono::milliseconds grab_timeout{2000};
};

struct ColorCalibrationResult {
  core::ColorChartDetection detection;
  core::ColorFitResult fit;
};

// Finds the chart in a demosaiced (RGB) picture and fits on it, without throwing on a bad
// picture: when the chart is not found or too few patches are measured, `*reason` says why and
// the fit is left empty (the detection is kept, for the review).
ColorCalibrationResult MeasureColorChart(const core::Image8& rgb, const core::ColorChart& chart, double black_dn,
                                         const ColorCalibrationOptions& options, std::string* reason);

// Fits on one picture of the chart; `source` names it in errors. The black level is the
// calibration's (`calibration.color.black_dn`), the result replaces `calibration->color`.
// Throws core::InputError when the chart is not found (with the detector's reason) or too few
// patches could be measured.
ColorCalibrationResult CalibrateColorFromPicture(const core::Image8& picture, core::PixelFormat format,
                                                 const std::string& source, const core::ColorChart& chart,
                                                 const ColorCalibrationOptions& options,
                                                 core::Calibration* calibration);

// Where the simulator's hands hold the chart: in view (at SimColorChartPlacement's default
// turn), or with part of it out of the picture (a capture the wizard must refuse).
enum class SimChartHold { kInView, kPartlyOutOfView };

// Shows the chart on a simulated rig for the scope's lifetime; takes it away on every way out.
// Does nothing on a real rig (the engineer holds the chart).
class SimChartInView {
 public:
  SimChartInView(hw::Rig& rig, const core::ColorChart& chart, SimChartHold hold = SimChartHold::kInView);
  ~SimChartInView();
  SimChartInView(const SimChartInView&) = delete;
  SimChartInView& operator=(const SimChartInView&) = delete;

 private:
  hw::Rig& rig_;
};

// On a simulated rig: the simulator places the chart in front of the camera (as an engineer
// would), one color picture is taken through the rig's camera (laser off, filter open), the
// chart is taken away again. The fit never reads the placement.
ColorCalibrationResult CalibrateColorOnSim(hw::Rig& rig, const core::ColorChart& chart,
                                           const ColorCalibrationOptions& options, core::Calibration* calibration);

// Where the simulator holds the chart: its middle at the camera's look-at point, facing the
// camera, turned by `turn_deg` about the vertical and `roll_deg` in its plane.
hw::sim::ColorChartPlacement SimColorChartPlacement(const core::ColorChart& chart,
                                                    const Eigen::Isometry3d& camera_from_world,
                                                    const Eigen::Vector3d& look_at_mm, double turn_deg = 12,
                                                    double roll_deg = 4);

// The printed report: every patch's corrected and reference sRGB and its error, the RMS with
// the white balance only and with the matrix, the matrix.
std::string ColorCalibrationReport(const ColorCalibrationResult& result);

}  // namespace colorscan::app
