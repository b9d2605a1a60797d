// colorscan-cli: the command-line face of colorscan (docs CLI.md). Links no Qt.
#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/cli/commands.h"
#include "core/common/errors.h"

int main(int argc, char** argv) {
  using namespace colorscan;
  // A file size limit (ulimit -f) must fail the write with a message (EFBIG), as a full disk
  // does, rather than kill the process with SIGXFSZ halfway through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"colorscan-cli: color 3D laser scanning from the command line"};
  app.require_subcommand(1);
  app::cli::Runner run;
  app::cli::AddScanCommand(app, run);
  app::cli::AddInfoCommand(app, run);
  app::cli::AddDemoCommand(app, run);
  app::cli::AddExportCommand(app, run);
  app::cli::AddReprocessCommand(app, run);
  app::cli::AddDevicesCommand(app, run);
  app::cli::AddCaptureCommand(app, run);
  app::cli::AddRigCommand(app, run);
  app::cli::AddCalibrateCommand(app, run);
  app::cli::AddMergeCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and usage
    return 2;
  }
  try {
    return run();
  } catch (const core::InputError& e) {
    std::cerr << "colorscan-cli: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "colorscan-cli: " << e.what() << "\n";
    return 1;
  }
}
