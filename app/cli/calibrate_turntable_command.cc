// `colorscan-cli calibrate turntable` (docs/calibration.md, "Turntable axis"): the turntable's
// axis and angle per step from views of the two-plane target on the platter, added to an
// existing calibration file (which must hold the camera calibration).
#include <filesystem>
#include <iostream>

#include "app/calibration/turntable_calibration.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "hardware/rig.h"

namespace colorscan::app::cli {
namespace {

struct TurntableArguments {
  std::string rig;
  std::string calibration;
  std::string target = "drone";
  std::string out;
  int views = 5;
  int spacing_steps = 0;
  unsigned seed = 1;
  bool quiet = false;
};

int RunTurntable(const TurntableArguments& a) {
  core::Calibration calibration = core::ReadCalibration(a.calibration);
  if (std::filesystem::is_directory(a.out) || !std::filesystem::is_directory(std::filesystem::absolute(a.out).parent_path()))
    throw core::InputError("--out " + a.out + ": needs a file name in an existing folder");
  TurntableCalibrationOptions options;
  if (a.target != "drone" && !std::filesystem::exists(a.target))
    throw core::InputError("--target " + a.target + ": the turntable is calibrated on the two-plane target (drone, or "
                           "a two-plane target JSON)");
  options.target = core::TwoPlaneTargetByName(a.target);
  options.views_per_turn = a.views;
  options.view_spacing_steps = a.spacing_steps;
  hw::Rig rig = hw::OpenRig(a.rig, {"", a.seed});
  if (calibration.camera.width_px != rig.camera->WidthPx() || calibration.camera.height_px != rig.camera->HeightPx())
    throw core::InputError("--calibration " + a.calibration + ": its camera is " + std::to_string(calibration.camera.width_px) +
                           "x" + std::to_string(calibration.camera.height_px) + ", the rig's is " +
                           std::to_string(rig.camera->WidthPx()) + "x" + std::to_string(rig.camera->HeightPx()));
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  // On a real rig the engineer has put the target on the platter; the simulator does it itself.
  const TurntableCalibrationResult result = rig.simulation ? CalibrateTurntableOnSim(rig, calibration, options, progress)
                                                           : CalibrateTurntable(rig, calibration, options, progress);
  std::cout << TurntableCalibrationReport(result);
  calibration.turntable = result.fit.axis;
  core::WriteCalibration(a.out, calibration);
  std::cout << "wrote the calibration with the turntable axis to " << a.out << "\n";
  return 0;
}

}  // namespace

void AddCalibrateTurntableCommand(CLI::App& calibrate, Runner& run) {
  auto args = std::make_shared<TurntableArguments>();
  CLI::App* turntable = calibrate.add_subcommand("turntable", "The turntable's axis and angle per step, target on the platter");
  turntable->add_option("--rig", args->rig, "a rig with a turntable (sim:turntable, sim:ideal:turntable, a rig file)")->required();
  turntable->add_option("--calibration", args->calibration, "CAL.json with the camera calibration")->required();
  turntable->add_option("--target", args->target, "drone, or a two-plane target JSON")->capture_default_str();
  turntable->add_option("--views", args->views, "views about step 0 (again one turn later)")
      ->check(CLI::Range(3, 15))
      ->capture_default_str();
  turntable->add_option("--spacing", args->spacing_steps, "turntable steps between views (0: half a frame's)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  turntable->add_option("--seed", args->seed, "simulated rigs: noise")->capture_default_str();
  turntable->add_option("--out", args->out, "CAL.json to write (may be the --calibration file)")->required();
  turntable->add_flag("--quiet", args->quiet, "no progress bar");
  turntable->callback([args, &run] { run = [args] { return RunTurntable(*args); }; });
}

}  // namespace colorscan::app::cli
