#include "app/calibration/turntable_calibration.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/camera_wizard.h"
#include "app/calibration/sim_target_views.h"
#include "core/calibration/camera_calibration.h"
#include "core/common/errors.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

// One view: turn, photograph, detect, PnP.
core::TurntableView TakeView(hw::Rig& rig, const core::Calibration& calibration, const TurntableCalibrationOptions& o,
                             int step, int number) {
  rig.positioner->TurnTo(step);
  const hw::Picture picture = CaptureTargetPicture(rig, o.grab_timeout);
  core::TurntableView view;
  view.name = "view " + std::to_string(number) + " (turntable step " + std::to_string(step) + ")";
  view.step = step;
  const core::PitDetection detection = core::DetectTwoPlaneTarget(picture.image, picture.format, o.target, o.detection);
  if (!detection.accepted) throw core::RuntimeError("calibrate turntable: " + view.name + ": " + detection.reason);
  const core::CalibrationView pits = ToCalibrationView(view.name, detection, o.target);
  view.world_from_target = calibration.camera_from_world.inverse() * core::EstimateTargetPose(calibration.camera, pits);
  view.target_points_mm = pits.x_in_target_mm;
  return view;
}

// Views at offset k * spacing from `base` for k = -(n-1)/2 .. n/2.
void TakeViewsAbout(hw::Rig& rig, const core::Calibration& calibration, const TurntableCalibrationOptions& o,
                    int base, int spacing, core::Progress& progress, int total, TurntableCalibrationResult* result) {
  for (int k = -(o.views_per_turn - 1) / 2; k <= o.views_per_turn / 2; ++k) {
    if (progress.IsCancelRequested()) throw core::RuntimeError("calibrate turntable: cancelled, nothing written");
    result->views.push_back(TakeView(rig, calibration, o, base + k * spacing, int(result->views.size()) + 1));
    progress.Report("turntable views", result->views.size(), std::size_t(total));
  }
}

// Returns the platter to step 0 whichever way the calibration ends.
class BackToZero {
 public:
  explicit BackToZero(hw::ObjectPositioner& positioner) : positioner_(positioner) {}
  ~BackToZero() {
    try {
      positioner_.TurnTo(0);
    } catch (...) {  // a failing motor is already being reported
    }
  }
  BackToZero(const BackToZero&) = delete;
  BackToZero& operator=(const BackToZero&) = delete;

 private:
  hw::ObjectPositioner& positioner_;
};

}  // namespace

std::string TurntableCalibrationOptions::Validate() const {
  if (const std::string problem = target.Validate(); !problem.empty()) return "target " + problem;
  if (views_per_turn < 3 || views_per_turn > 15) return "views_per_turn must be from 3 to 15";
  if (view_spacing_steps < 0) return "view_spacing_steps must not be negative (0: half the steps per frame)";
  return {};
}

TurntableCalibrationResult CalibrateTurntable(hw::Rig& rig, const core::Calibration& calibration,
                                              const TurntableCalibrationOptions& o, core::Progress& progress) {
  if (const std::string problem = o.Validate(); !problem.empty()) throw core::InputError("calibrate turntable: " + problem);
  if (!rig.positioner || !rig.positioner->TurnTo(0))
    throw core::InputError("calibrate turntable: rig " + rig.name + " has no turntable (the rig file's \"turntable\", "
                           "or a simulated rig name with :turntable)");
  BackToZero back(*rig.positioner);
  const int spacing = o.view_spacing_steps > 0 ? o.view_spacing_steps : rig.positioner->TurntableStepsPerFrame() / 2;
  if (spacing < 1) throw core::InputError("calibrate turntable: give the view spacing in steps (the rig's turntable has no steps per frame)");
  const int total = o.views_per_turn * (o.second_turn ? 2 : 1);
  TurntableCalibrationResult result;
  TakeViewsAbout(rig, calibration, o, 0, spacing, progress, total, &result);
  result.fit = core::FitTurntableAxis(result.views, o.fit);
  if (o.second_turn) {
    // One full turn by the first fit's angle per step: the same views, 360 degrees on.
    const int steps_per_turn = int(std::lround(360.0 / result.fit.axis.deg_per_step));
    TakeViewsAbout(rig, calibration, o, steps_per_turn, spacing, progress, total, &result);
    result.fit = core::FitTurntableAxis(result.views, o.fit);
  }
  if (!result.fit.bad_views.empty())
    throw core::RuntimeError("calibrate turntable: these views do not fit one axis (the target moved on the platter?): " +
                             result.fit.bad_views);
  return result;
}

TurntableCalibrationResult CalibrateTurntableOnSim(hw::Rig& rig, const core::Calibration& calibration,
                                                   const TurntableCalibrationOptions& options, core::Progress& progress) {
  if (!rig.simulation) throw core::InputError("calibrate turntable: --rig " + rig.name + " is not simulated");
  hw::sim::SimWorld& world = *rig.simulation;
  // The home place of the laser wizard, now on the platter (the engineer's hands).
  world.ShowTarget(SimLaserPlacements(options.target, world.true_calibration().camera_from_world, 1).front());
  try {
    TurntableCalibrationResult result = CalibrateTurntable(rig, calibration, options, progress);
    world.ShowTarget(std::nullopt);
    return result;
  } catch (...) {
    world.ShowTarget(std::nullopt);
    throw;
  }
}

std::string TurntableCalibrationReport(const TurntableCalibrationResult& r) {
  const core::TurntableAxis& a = r.fit.axis;
  std::ostringstream out;
  out << std::fixed << std::setprecision(6);
  out << "turntable axis from " << a.views << " views\n"
      << "  direction      (" << a.axis_dir.x() << ", " << a.axis_dir.y() << ", " << a.axis_dir.z() << "), sd "
      << a.axis_dir_sd_deg << " deg\n"
      << "  point          (" << std::setprecision(4) << a.axis_point_mm.x() << ", " << a.axis_point_mm.y() << ", "
      << a.axis_point_mm.z() << ") mm, sd " << a.axis_point_sd_mm << " mm (across the axis)\n"
      << std::setprecision(8) << "  angle per step " << a.deg_per_step << " deg, sd " << a.deg_per_step_sd << " deg ("
      << std::setprecision(5) << 100 * a.deg_per_step_sd / a.deg_per_step << " %)\n"
      << std::setprecision(4) << "  residual RMS   " << a.rms_mm << " mm\n";
  for (std::size_t v = 0; v < r.views.size(); ++v)
    out << "  " << r.views[v].name << ": turned " << r.fit.view_angle_deg[v] << " deg (" << std::showpos
        << r.fit.view_angle_residual_deg[v] << std::noshowpos << " deg from the fit), RMS " << r.fit.view_rms_mm[v]
        << " mm\n";
  return out.str();
}

}  // namespace colorscan::app
