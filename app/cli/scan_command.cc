#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app::cli {

namespace {
struct ScanArguments {
  std::string rig = "sim";
  std::string object;
  std::string calibration;
  std::string out;
  int frames = 1;
  int stride = 1;
  unsigned seed = 1;
  bool force = false;
  bool quiet = false;
};

int RunScan(const ScanArguments& a) {
  // Check all input before touching anything on disk.
  core::Calibration calibration;
  if (!a.calibration.empty()) calibration = core::ReadCalibration(a.calibration);
  if (!a.calibration.empty() && calibration.laser.empty())
    throw core::InputError("--calibration " + a.calibration + ": it has no laser calibration yet (run calibrate laser)");
  if (!a.object.empty() && !std::filesystem::exists(a.object))
    throw core::InputError("--object " + a.object + ": no such file");
  if (std::filesystem::exists(a.out) && !std::filesystem::is_empty(a.out) && !a.force)
    throw core::InputError("--out " + a.out + ": the folder exists and is not empty (give --force to write into it)");
  hw::Rig rig = hw::OpenRig(a.rig, {a.object, a.seed});
  if (a.calibration.empty()) {
    if (!rig.simulation)
      throw core::InputError("--calibration is required for a real rig (only a simulated rig has a true calibration)");
    calibration = rig.simulation->true_calibration();
  }
  if (calibration.camera.width_px != rig.camera->WidthPx() || calibration.camera.height_px != rig.camera->HeightPx())
    throw core::InputError("--calibration " + a.calibration + ": it is for a " +
                           std::to_string(calibration.camera.width_px) + "x" +
                           std::to_string(calibration.camera.height_px) + " camera, the rig's is " +
                           std::to_string(rig.camera->WidthPx()) + "x" + std::to_string(rig.camera->HeightPx()));
  PrepareOutputDirectory(a.out, a.force);

  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  ScanOptions options;
  options.frames = a.frames;
  options.project_dir = a.out;
  options.frame.step_stride = a.stride;
  const ScanResult result = ScanProject(rig, calibration, a.rig,
                                        a.calibration.empty() ? "simulator truth" : a.calibration, options, progress);
  std::size_t points = 0;
  for (const auto& f : result.manifest.frames) points += f.points;
  std::cout << "scanned " << result.manifest.frames.size() << " frame(s), " << points << " points, into " << a.out
            << "\n";
  if (result.cancelled) {
    std::cerr << "colorscan-cli: interrupted: laser off, " << result.manifest.frames.size()
              << " completed frame(s) kept in " << a.out << "\n";
    return 130;
  }
  return 0;
}
}  // namespace

void AddScanCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<ScanArguments>();
  CLI::App* scan = app.add_subcommand("scan", "Scan frames on a rig into a project folder");
  scan->add_option("--rig", args->rig, "sim, sim:ideal, or a rig file (.json)")->capture_default_str();
  scan->add_option("--object", args->object, "simulated rigs: a mesh (.ply/.obj) instead of the built-in object");
  scan->add_option("--calibration", args->calibration, "CAL.json (may be left out only for a simulated rig)");
  scan->add_option("--frames", args->frames, "number of frames (the object is turned between them)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  scan->add_option("--stride", args->stride, "use every Nth laser step (1 = all)")->check(CLI::Range(1, 64))->capture_default_str();
  scan->add_option("--seed", args->seed, "simulated rigs: noise and object placement")->capture_default_str();
  scan->add_option("--out", args->out, "the project folder to write")->required();
  scan->add_flag("--force", args->force, "write into an existing, non-empty --out folder");
  scan->add_flag("--quiet", args->quiet, "no progress bar");
  scan->callback([args, &run] { run = [args] { return RunScan(*args); }; });
}

}  // namespace colorscan::app::cli
