// `colorscan-cli check`: the calibration check on a sphere bar or a flat plate (VDI/VDE 2634
// part 2; docs/calibration.md, "Checking a calibration").
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/calibration/artifact_check.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app::cli {
namespace {

struct CheckArguments {
  std::string rig = "sim:sphere-bar";
  std::string calibration;
  std::string artifact;
  std::string out;
  int positions = 3;
  int stride = 1;
  unsigned seed = 1;
  bool force = false;
  bool quiet = false;
};

// The calibration file is read before the rig opens (bad input fails at once); a simulated
// rig without one uses its true calibration.
std::optional<core::Calibration> ReadCalibrationFile(const CheckArguments& a) {
  if (a.calibration.empty()) return std::nullopt;
  core::Calibration calibration = core::ReadCalibration(a.calibration);
  if (calibration.laser.empty())
    throw core::InputError("--calibration " + a.calibration + ": it has no laser calibration yet (run calibrate laser)");
  return calibration;
}

core::Calibration CalibrationForRig(const CheckArguments& a, std::optional<core::Calibration> file, const hw::Rig& rig) {
  if (!file) {
    if (!rig.simulation)
      throw core::InputError("--calibration is required for a real rig (only a simulated rig has a true calibration)");
    return rig.simulation->true_calibration();
  }
  if (file->camera.width_px != rig.camera->WidthPx() || file->camera.height_px != rig.camera->HeightPx())
    throw core::InputError("--calibration " + a.calibration + ": it is for a " + std::to_string(file->camera.width_px) +
                           "x" + std::to_string(file->camera.height_px) + " camera, not the rig's");
  return *file;
}

core::CheckArtifact ArtifactForRig(const CheckArguments& a, std::optional<core::CheckArtifact> file, const hw::Rig& rig) {
  if (file) return *file;
  if (auto builtin = BuiltinArtifactOfRig(rig)) return *builtin;
  throw core::InputError("--artifact is required: rig " + a.rig +
                         " does not scan a built-in artifact (sim:sphere-bar, sim:flat-plate)");
}

int RunCheck(const CheckArguments& a) {
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  // All input checked before the rig moves: the artifact file, the calibration, --out.
  if (!a.out.empty() && std::filesystem::exists(a.out) && !a.force)
    throw core::InputError("--out " + a.out + ": the file exists (give --force to replace it)");
  if (!a.out.empty() && !std::filesystem::is_directory(std::filesystem::absolute(a.out).parent_path()))
    throw core::InputError("--out " + a.out + ": its folder does not exist");
  std::optional<core::CheckArtifact> artifact_file;
  if (!a.artifact.empty()) artifact_file = core::CheckArtifactByName(a.artifact);
  std::optional<core::Calibration> calibration_file = ReadCalibrationFile(a);
  hw::Rig rig = hw::OpenRig(a.rig, {"", a.seed});
  const core::CheckArtifact artifact = ArtifactForRig(a, std::move(artifact_file), rig);
  const core::Calibration calibration = CalibrationForRig(a, std::move(calibration_file), rig);
  ArtifactCheckOptions options;
  options.positions = a.positions;
  options.frame.step_stride = a.stride;
  const ArtifactCheckReport report = RunArtifactCheck(rig, calibration, artifact, options, progress);
  std::cout << CheckReportText(report);
  if (!a.out.empty()) core::WriteFileAtomically(a.out, CheckReportJson(report));
  if (report.cancelled) return 130;
  return report.Passed() ? 0 : 1;
}

}  // namespace

void AddCheckCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* check = app.add_subcommand(
      "check", "Scan a sphere bar or a flat plate and report the VDI/VDE 2634-2 figures (PF, PS, SD, F)");
  check->add_option("--rig", args->rig, "sim:sphere-bar, sim:flat-plate (also sim:ideal:...), or a rig file (.json)")
      ->capture_default_str();
  check->add_option("--calibration", args->calibration, "CAL.json (may be left out only for a simulated rig)");
  check->add_option("--artifact", args->artifact,
                    "sphere-bar, flat-plate or an artifact JSON (its certificate); default: the simulated rig's "
                    "artifact. The limits are the rig's (its file's check_limits)");
  check->add_option("--out", args->out, "write the report as JSON to this file");
  check->add_option("--positions", args->positions, "positions of the artifact (frames 0, 1, ...)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  check->add_option("--stride", args->stride, "use every Nth laser step (1 = all)")->check(CLI::Range(1, 64))->capture_default_str();
  check->add_option("--seed", args->seed, "simulated rigs: noise and artifact placement")->capture_default_str();
  check->add_flag("--force", args->force, "replace an existing --out file");
  check->add_flag("--quiet", args->quiet, "no progress bar");
  check->callback([args, &run] { run = [args] { return RunCheck(*args); }; });
}

}  // namespace colorscan::app::cli
