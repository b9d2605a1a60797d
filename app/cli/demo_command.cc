#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/demo/demo.h"

namespace colorscan::app::cli {

void AddDemoCommand(CLI::App& app, Runner& run) {
  auto options = std::make_shared<DemoOptions>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* demo = app.add_subcommand("demo", "The main job on the simulated rig: scan, model, picture, report");
  demo->add_option("--out", options->out_dir, "the folder to write (model.ply, model.png, report.json, project/)")
      ->required();
  demo->add_flag("--quick", options->quick, "fewer, coarser frames");
  demo->add_flag("--force", options->force, "write into an existing, non-empty --out folder");
  demo->add_flag("--quiet", *quiet, "no progress bar");
  demo->callback([options, quiet, &run] {
    run = [options, quiet] {
      TerminalProgress progress(*quiet);
      CancelOnSignal cancel_on_signal(progress);
      const DemoResult r = RunDemo(*options, progress);
      std::cout << "demo: " << r.frames << " frame(s) scanned; model " << r.model_points
                << " points, surface RMS " << r.surface_rms_mm << " mm, color RMSE " << r.color_rmse
                << "; wrote " << options->out_dir << "/{model.ply,model.png,report.json}\n";
      return r.cancelled ? 130 : 0;
    };
  });
}

}  // namespace colorscan::app::cli
