#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/rigcheck/rig_check.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/safety/alignment_mode.h"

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

struct AlignArguments {
  std::string rig;
  bool confirm_laser = false;
  int seconds = 60;
};

// The service alignment mode: the laser on continuously (filter closed) to focus and align it,
// only with --confirm-laser, off by itself after --seconds, on Ctrl-C, and on every way out.
int RunAlign(const AlignArguments& a) {
  hw::AlignmentOptions options;
  options.confirmed = a.confirm_laser;
  options.duration = std::chrono::seconds(a.seconds);
  if (!a.confirm_laser)  // the flag by name; AlignmentOptions::Validate() says why it is needed
    throw core::InputError(
        "rig align: the laser stays on continuously, which needs explicit confirmation: give --confirm-laser "
        "(eye protection on, beam path clear)");
  options.Validate();  // before anything is opened
  TerminalProgress progress(false);
  CancelOnSignal cancel_on_signal(progress);
  hw::Rig rig = hw::OpenRig(a.rig);
  if (!rig.laser) throw core::InputError("rig " + a.rig + " has no laser");
  if (rig.filter) rig.filter->MoveTo(hw::Filter::Position::kClosed);
  std::cerr << "ALIGNMENT MODE: the laser is ON for at most " << a.seconds << " s (Ctrl-C ends it)\n";
  const hw::AlignmentEnd end = hw::RunAlignmentMode(*rig.laser, options, progress);
  if (rig.filter) rig.filter->MoveTo(hw::Filter::Position::kOpen);
  std::cout << "alignment mode ended (" << (end == hw::AlignmentEnd::kTimeout ? "timeout" : "cancelled")
            << "): the laser is " << (rig.laser->IsOn() ? "ON" : "off") << "\n";
  return end == hw::AlignmentEnd::kTimeout ? 0 : 130;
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

  auto align = std::make_shared<AlignArguments>();
  CLI::App* align_command =
      rig->add_subcommand("align", "Service alignment mode: the laser on continuously, for at most --seconds");
  align_command->add_option("RIG", align->rig, "sim, sim:ideal or a rig file (.json)")->required();
  align_command->add_flag("--confirm-laser", align->confirm_laser,
                          "required: eye protection on, beam path clear, the laser may be on continuously");
  align_command->add_option("--seconds", align->seconds, "the laser goes off by itself after this long")
      ->check(CLI::Range(1, 600))
      ->capture_default_str();
  align_command->callback([align, &run] { run = [align] { return RunAlign(*align); }; });
}

}  // namespace colorscan::app::cli
