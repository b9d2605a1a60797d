#include "app/calibration/color_calibration.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/calibration/calibration_capture.h"
#include "core/common/errors.h"
#include "core/image/bayer.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

// How far (mm, along the camera's x) the partly-out-of-view hold moves the chart: half its
// width leaves its right columns outside the picture on the simulated rigs.
constexpr double kOutOfViewShiftMm = 75;

std::string Triple(const Eigen::Vector3d& v) {
  char text[64];
  std::snprintf(text, sizeof text, "%3.0f %3.0f %3.0f", v[0], v[1], v[2]);
  return text;
}

}  // namespace

ColorCalibrationResult MeasureColorChart(const core::Image8& rgb, const core::ColorChart& chart, double black_dn,
                                         const ColorCalibrationOptions& options, std::string* reason) {
  ColorCalibrationResult result;
  reason->clear();
  result.detection = core::DetectColorChart(rgb, chart, options.detection);
  if (!result.detection.found) {
    *reason = "the color chart " + chart.name + " was not found: " + result.detection.reason;
    return result;
  }
  try {
    result.fit = core::FitColorCorrection(chart, result.detection.patch_dn, black_dn, options.fit);
  } catch (const core::InputError& e) {
    *reason = e.what();
  }
  return result;
}

ColorCalibrationResult CalibrateColorFromPicture(const core::Image8& picture, core::PixelFormat format,
                                                 const std::string& source, const core::ColorChart& chart,
                                                 const ColorCalibrationOptions& options,
                                                 core::Calibration* calibration) {
  std::string reason;
  ColorCalibrationResult result =
      MeasureColorChart(core::ToRgb(picture, format), chart, calibration->color.black_dn, options, &reason);
  if (!reason.empty()) throw core::InputError(source + ": " + reason);
  calibration->color = result.fit.response;
  return result;
}

hw::sim::ColorChartPlacement SimColorChartPlacement(const core::ColorChart& chart,
                                                    const Eigen::Isometry3d& camera_from_world,
                                                    const Eigen::Vector3d& look_at_mm, double turn_deg,
                                                    double roll_deg) {
  // Chart axes start as the camera's (x right, y down, z away), so its face looks at the camera.
  const Eigen::Matrix3d world_from_camera = camera_from_world.linear().transpose();
  const Eigen::Matrix3d rotation = world_from_camera *
                                   Eigen::AngleAxisd(turn_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitZ());
  hw::sim::ColorChartPlacement p;
  p.chart = chart;
  p.world_from_chart = Eigen::Isometry3d::Identity();
  p.world_from_chart.linear() = rotation;
  p.world_from_chart.translation() = look_at_mm - rotation * Eigen::Vector3d(chart.WidthMm() / 2, chart.HeightMm() / 2, 0);
  return p;
}

SimChartInView::SimChartInView(hw::Rig& rig, const core::ColorChart& chart, SimChartHold hold) : rig_(rig) {
  if (!rig_.simulation) return;
  hw::sim::SimWorld& world = *rig_.simulation;
  const auto& look_at = world.rig().camera.look_at_mm;
  const Eigen::Isometry3d& camera_from_world = world.true_calibration().camera_from_world;
  // The engineer's hands: where the chart is held; the fit only sees the picture.
  hw::sim::ColorChartPlacement placement =
      SimColorChartPlacement(chart, camera_from_world, Eigen::Vector3d(look_at[0], look_at[1], look_at[2]));
  if (hold == SimChartHold::kPartlyOutOfView)
    placement.world_from_chart.translation() +=
        camera_from_world.linear().transpose() * Eigen::Vector3d(kOutOfViewShiftMm, 0, 0);
  world.ShowColorChart(placement);
}

SimChartInView::~SimChartInView() {
  if (rig_.simulation) rig_.simulation->ShowColorChart(std::nullopt);
}

ColorCalibrationResult CalibrateColorOnSim(hw::Rig& rig, const core::ColorChart& chart,
                                           const ColorCalibrationOptions& options, core::Calibration* calibration) {
  if (!rig.simulation) throw core::InputError("this calibration run needs a simulated rig (--rig sim or sim:ideal)");
  hw::Picture picture;
  {
    const SimChartInView held(rig, chart);
    picture = CaptureTargetPicture(rig, options.grab_timeout);
  }
  return CalibrateColorFromPicture(picture.image, picture.format, "the simulated chart picture", chart, options,
                                   calibration);
}

std::string ColorCalibrationReport(const ColorCalibrationResult& r) {
  std::ostringstream out;
  out << "color chart: " << r.detection.patches_outlined << " patches outlined, grid fit "
      << r.detection.outline_rms_px << " px RMS\n";
  for (const std::string& u : r.detection.unmeasured) out << "  not measured: " << u << "\n";
  out << "  patch              corrected   reference   error (8-bit sRGB RMS)\n";
  for (const core::PatchError& p : r.fit.patches) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-18s %s   %s   %5.2f\n", p.name.c_str(), Triple(p.corrected_srgb).c_str(),
                  Triple(p.reference_srgb).c_str(), p.rms);
    out << line;
  }
  out << "  RMS over the patches: " << r.fit.rms << " with the color matrix, " << r.fit.rms_white_balance_only
      << " with the white balance alone\n";
  const core::ColorResponse& c = r.fit.response;
  out << "  white balance: black " << c.black_dn << " DN, white " << c.white_dn.transpose() << " DN\n";
  out << "  color matrix (rows R, G, B):\n";
  for (int k = 0; k < 3; ++k) out << "    " << c.ccm.row(k) << "\n";
  return out.str();
}

}  // namespace colorscan::app
