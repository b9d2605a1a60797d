#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/project/project.h"
#include "app/project/recovery.h"
#include "app/scan/scan_session.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/log/session_log.h"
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
  bool keep_raw = false;
  std::string resume;  // a project folder to carry on
  std::string line_method = "gaussian";
  bool paint_correction = false;
  std::string laser_exposure = "fixed";
  std::vector<double> exposure_factors = {1, 4};
};

// The laser line method and the laser exposure control of `scan` (issue 4): from its options,
// or from the project's plan when resuming, so every frame of a project is made alike.
void ApplyLineOptions(const ScanPlan& plan, FrameScanOptions& frame) {
  frame.pipeline.line.method = core::LineMethodFromName(plan.line_method);
  frame.pipeline.paint_correction = plan.paint_correction;
  frame.laser_exposure.mode = core::ExposureModeFromName(plan.laser_exposure);
  frame.laser_exposure.multi_factors = plan.laser_exposure_factors;
  if (const std::string problem = frame.laser_exposure.Validate(); !problem.empty())
    throw core::InputError("--laser-exposure-factors: " + problem);
}

ScanPlan PlanOf(const ScanArguments& a) {
  ScanPlan plan{a.frames, a.stride, a.seed, "", a.keep_raw};
  plan.line_method = a.line_method;
  plan.paint_correction = a.paint_correction;
  plan.laser_exposure = a.laser_exposure;
  plan.laser_exposure_factors = a.exposure_factors;
  return plan;
}

int ReportScan(const ScanResult& result, const std::string& dir) {
  std::size_t points = 0;
  for (const auto& f : result.manifest.frames) points += f.points;
  std::cout << "scanned " << result.manifest.frames.size() << " frame(s), " << points << " points, into " << dir << "\n";
  if (result.cancelled) {
    std::cerr << "colorscan-cli: interrupted: laser off, " << result.manifest.frames.size()
              << " completed frame(s) kept in " << dir << " (carry on with: scan --resume " << dir << ")\n";
    return 130;
  }
  return 0;
}

// `scan --resume PROJECT`: recover the project (app/project/recovery.h), then scan the frames
// its plan still lacks with the rig, calibration copy and settings it was started with.
int RunResume(const ScanArguments& a, core::Progress& progress) {
  const RecoveryReport recovered = RecoverProject(a.resume);
  for (const auto& f : recovered.removed_files) std::cerr << "colorscan-cli: removed the leftover " << f << "\n";
  for (int i : recovered.adopted_frames) std::cerr << "colorscan-cli: frame " << i << " was complete on disk: kept\n";
  core::log::AddProjectLog(a.resume);
  for (const auto& f : recovered.removed_files) core::log::Warn("resume: removed the leftover " + f);
  const ProjectManifest& m = recovered.manifest;
  const int next = m.frames.empty() ? 0 : m.frames.back().index + 1;
  if (next >= m.plan.frames) {
    std::cout << a.resume << ": all " << m.plan.frames << " planned frame(s) are scanned; nothing to resume\n";
    return 0;
  }
  const core::Calibration calibration = core::ReadCalibration(a.resume + "/" + m.calibration_file);
  hw::Rig rig = hw::OpenRig(m.rig, {m.plan.object, m.plan.seed});
  ScanOptions options;
  options.frames = m.plan.frames;
  options.project_dir = a.resume;
  ApplyLineOptions(m.plan, options.frame);
  options.frame.step_stride = m.plan.step_stride;
  options.first_frame = next;
  options.plan = m.plan;
  std::cerr << "colorscan-cli: resuming " << a.resume << " at frame " << next << " of " << m.plan.frames << "\n";
  return ReportScan(ScanProject(rig, calibration, m.rig, m.calibration_source, options, progress), a.resume);
}

int ScanOrResume(const ScanArguments& a) {
  // SIGINT/SIGTERM stop the scan cleanly from the first moment: opening a rig can take
  // seconds, and a signal then must not kill the process (it ends at the first safe point).
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  if (!a.resume.empty()) return RunResume(a, progress);
  if (a.out.empty()) throw core::InputError("--out is required (or --resume PROJECT)");
  // Check all input before touching anything on disk.
  core::Calibration calibration;
  if (!a.calibration.empty()) calibration = core::ReadCalibration(a.calibration);
  if (!a.calibration.empty() && calibration.laser.empty())
    throw core::InputError("--calibration " + a.calibration + ": it has no laser calibration yet (run calibrate laser)");
  if (!a.object.empty() && !std::filesystem::exists(a.object))
    throw core::InputError("--object " + a.object + ": no such file");
  ScanPlan plan = PlanOf(a);
  FrameScanOptions frame;
  ApplyLineOptions(plan, frame);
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
  if (progress.IsCancelRequested()) {
    std::cerr << "colorscan-cli: interrupted before the scan started: laser off, nothing written\n";
    return 130;
  }
  PrepareOutputDirectory(a.out, a.force);
  core::log::AddProjectLog(a.out);

  ScanOptions options;
  options.frames = a.frames;
  options.project_dir = a.out;
  options.frame = frame;
  options.frame.step_stride = a.stride;
  // The object by absolute path, so `scan --resume` finds it from any folder.
  plan.object = a.object.empty() ? "" : std::filesystem::absolute(a.object).string();
  options.plan = plan;
  return ReportScan(ScanProject(rig, calibration, hw::PersistentRigSpec(a.rig),
                                a.calibration.empty() ? "simulator truth" : a.calibration, options, progress),
                    a.out);
}

// A frame that failed (docs/reliability.md): the message names it and what is kept; the
// operator is told how to carry on.
int RunScan(const ScanArguments& a) {
  try {
    return ScanOrResume(a);
  } catch (const FrameFailedError& e) {
    std::cerr << "colorscan-cli: " << e.what()
              << " (carry on with: colorscan-cli scan --resume " << (a.resume.empty() ? a.out : a.resume) << ")\n";
    return 1;
  }
}
}  // namespace

void AddScanCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<ScanArguments>();
  CLI::App* scan = app.add_subcommand("scan", "Scan frames on a rig into a project folder");
  scan->add_option("--rig", args->rig,
                   "sim, sim:ideal (either may end in :pebble, :dark-vase, :sphere-bar or :flat-plate: another built-in object), or a rig "
                   "file (.json); sim:faults=... injects faults")
      ->capture_default_str();
  scan->add_option("--object", args->object, "simulated rigs: a mesh (.ply/.obj) instead of the built-in object");
  scan->add_option("--calibration", args->calibration, "CAL.json (may be left out only for a simulated rig)");
  scan->add_option("--frames", args->frames, "number of frames (the object is turned between them)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  scan->add_option("--stride", args->stride, "use every Nth laser step (1 = all)")->check(CLI::Range(1, 64))->capture_default_str();
  scan->add_option("--seed", args->seed, "simulated rigs: noise and object placement")->capture_default_str();
  scan->add_option("--out", args->out, "the project folder to write (required unless --resume)");
  scan->add_flag("--keep-raw", args->keep_raw, "keep the raw pictures (about 3 MB a frame, docs/project-format.md) for `reprocess`");
  scan->add_option("--line-method", args->line_method, "laser line extraction: gaussian (log-parabola fit), cog (centre of gravity) or steger (ridge detector)")
      ->check(CLI::IsMember({"gaussian", "cog", "steger"}))
      ->capture_default_str();
  scan->add_option("--laser-exposure", args->laser_exposure,
                   "laser pictures' exposure: fixed (the camera's), auto (set per step from the line's peaks) or multi (several per step, merged)")
      ->check(CLI::IsMember({"fixed", "auto", "multi"}))
      ->capture_default_str();
  scan->add_option("--laser-exposure-factors", args->exposure_factors,
                   "--laser-exposure multi: the exposures of a step as multiples of the auto exposure")
      ->delimiter(',')
      ->capture_default_str();
  scan->add_flag("--paint-correction", args->paint_correction,
                 "divide the laser lines by the color picture's paint (docs/merging.md, \"Line-wise offsets\"; off by default)");
  CLI::Option* resume =
      scan->add_option("--resume", args->resume, "carry on an interrupted scan of this project with its own settings");
  // A resume takes every setting from the project: giving one again would be ignored, so it is refused.
  for (const char* name : {"--out", "--rig", "--object", "--calibration", "--frames", "--stride", "--seed", "--keep-raw", "--line-method",
                           "--paint-correction", "--laser-exposure", "--laser-exposure-factors"})
    resume->excludes(scan->get_option(name));
  scan->add_flag("--force", args->force, "write into an existing, non-empty --out folder");
  scan->add_flag("--quiet", args->quiet, "no progress bar");
  scan->callback([args, &run] { run = [args] { return RunScan(*args); }; });
}

}  // namespace colorscan::app::cli
