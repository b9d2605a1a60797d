// `colorscan-cli reprocess PROJECT --calibration CAL.json` (docs CLI.md): re-triangulate the
// kept raw pictures of every frame with a new calibration (app/project/reprocess.h).
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/project/reprocess.h"
#include "core/calibration/calibration_file.h"

namespace colorscan::app::cli {
namespace {

struct ReprocessArguments {
  std::string project, calibration;
  bool quiet = false;
};

int RunReprocess(const ReprocessArguments& a) {
  const core::Calibration calibration = core::ReadCalibration(a.calibration);  // bad input: before any change
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  const ReprocessResult r = ReprocessProject(a.project, calibration, a.calibration, {}, progress);
  std::cout << "reprocessed " << r.manifest.frames.size() << " frame(s) of " << a.project << " with " << a.calibration
            << ": " << r.points_before << " points before, " << r.points_after << " after\n";
  if (r.cancelled) {
    std::cerr << "colorscan-cli: interrupted: the frames done so far use the new calibration; run reprocess again\n";
    return 130;
  }
  return 0;
}

}  // namespace

void AddReprocessCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<ReprocessArguments>();
  CLI::App* cmd = app.add_subcommand("reprocess", "Re-triangulate a project's kept raw pictures with a new calibration");
  cmd->add_option("PROJECT", args->project, "a project scanned with --keep-raw")->required();
  cmd->add_option("--calibration", args->calibration, "CAL.json")->required();
  cmd->add_flag("--quiet", args->quiet, "no progress bar");
  cmd->callback([args, &run] { run = [args] { return RunReprocess(*args); }; });
}

}  // namespace colorscan::app::cli
