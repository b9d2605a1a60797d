#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/rigcheck/rig_check.h"
#include "hardware/rig.h"

namespace colorscan::app::cli {
namespace {

struct RigCheckArguments {
  std::string rig;
  bool confirm_laser = false;
  bool quiet = false;
};

int RunRigCheck(const RigCheckArguments& a) {
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  hw::Rig rig = hw::OpenRig(a.rig);  // validates the file: a bad field is exit 2
  std::cout << "rig " << rig.name << ": configuration valid\n";
  RigCheckOptions options;
  options.laser_confirmed = a.confirm_laser;
  int failed = 0;
  for (const DeviceCheck& c : CheckRig(rig, options, progress)) {
    const char* status = c.status == DeviceCheck::Status::kOk       ? "ok"
                         : c.status == DeviceCheck::Status::kFailed ? "FAILED"
                                                                    : "skipped";
    std::cout << "  " << c.device << ": " << status << ": " << c.message << "\n";
    failed += c.status == DeviceCheck::Status::kFailed;
  }
  std::cout << (failed ? "rig check: " + std::to_string(failed) + " device(s) failed\n" : "rig check: all ok\n");
  return failed ? 1 : 0;
}

}  // namespace

void AddRigCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<RigCheckArguments>();
  CLI::App* rig = app.add_subcommand("rig", "Rig configuration tools");
  rig->require_subcommand(1);
  CLI::App* check = rig->add_subcommand("check", "Validate a rig config and exercise each device once");
  check->add_option("RIG", args->rig, "sim, sim:ideal, aravis:ID_OR_ADDRESS or a rig file (.json)")->required();
  check->add_flag("--confirm-laser", args->confirm_laser,
                  "also turn the laser on for one laser picture (eye protection on, beam path clear)");
  check->add_flag("--quiet", args->quiet, "no progress bar");
  check->callback([args, &run] { run = [args] { return RunRigCheck(*args); }; });
}

}  // namespace colorscan::app::cli
