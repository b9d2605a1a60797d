// colorscan-cli: the command-line face of colorscan (docs CLI.md). Links no Qt.
#include <csignal>
#include <cstdio>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/session_log_cli.h"
#include "core/common/errors.h"

namespace {

// CLI11 says only "A subcommand is required" for a misspelt command: name it and the commands.
bool RefuseUnknownCommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::string known;
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->get_name() == word) return false;
    known += (known.empty() ? "" : ", ") + command->get_name();
  }
  std::cerr << "colorscan-cli: unknown command '" << word << "' (expected one of: " << known << ")\n";
  return true;
}

}  // namespace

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
  app::cli::AddSupportBundleCommand(app, run);
  app::cli::AddCheckCommand(app, run);
  if (RefuseUnknownCommand(app, argc, argv)) return 2;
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
  app::cli::StartCliSessionLog(argc, argv);
  try {
    return app::cli::LogExit(run());
  } catch (const core::InputError& e) {
    std::cerr << "colorscan-cli: " << e.what() << "\n";
    return app::cli::LogExit(2, e.what());
  } catch (const std::exception& e) {
    std::cerr << "colorscan-cli: " << e.what() << "\n";
    return app::cli::LogExit(1, e.what());
  }
}
