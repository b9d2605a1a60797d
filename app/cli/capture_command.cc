#include <filesystem>
#include <iostream>

#include "app/capture/capture_session.h"
#include "app/cli/commands.h"
#include "app/cli/terminal_progress.h"
#include "app/project/project.h"
#include "core/common/errors.h"
#include "hardware/rig.h"

namespace colorscan::app::cli {
namespace {

struct CaptureArguments {
  std::string rig = "sim";
  std::string out;
  int count = 1;
  std::string laser = "off";
  std::string filter = "open";
  int timeout_ms = 0;
  bool force = false;
  bool quiet = false;
};

int RunCapture(const CaptureArguments& a) {
  if (std::filesystem::exists(a.out) && !std::filesystem::is_empty(a.out) && !a.force)
    throw core::InputError("--out " + a.out + ": the folder exists and is not empty (give --force to write into it)");
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);  // before opening: that can take seconds
  hw::Rig rig = hw::OpenRig(a.rig);
  CaptureOptions options;
  options.count = a.count;
  options.out_dir = a.out;
  options.laser_on = a.laser == "on";
  options.filter_closed = a.filter == "closed";
  options.grab_timeout = std::chrono::milliseconds(a.timeout_ms);
  if (options.laser_on && !rig.laser) throw core::InputError("--laser on: rig " + a.rig + " has no laser");
  if (options.filter_closed && !rig.filter) throw core::InputError("--filter closed: rig " + a.rig + " has no filter");
  PrepareOutputDirectory(a.out, a.force);
  const CaptureResult result = CapturePictures(rig, options, progress);
  std::cout << "captured " << result.written << " picture(s) from " << rig.camera->Id() << " into " << a.out << "\n";
  if (result.cancelled) {
    std::cerr << "colorscan-cli: interrupted: laser off, " << result.written << " picture(s) kept in " << a.out << "\n";
    return 130;
  }
  return 0;
}

}  // namespace

void AddCaptureCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<CaptureArguments>();
  CLI::App* capture = app.add_subcommand("capture", "Take N pictures as PNG with a JSON sidecar of the camera settings");
  capture->add_option("--rig", args->rig, "sim, sim:ideal, aravis:ID_OR_ADDRESS or a rig file (.json)")
      ->capture_default_str();
  capture->add_option("--count", args->count, "number of pictures")->required()->check(CLI::Range(1, 100000));
  capture->add_option("--out", args->out, "the folder to write picture_NNN.png and .json into")->required();
  capture->add_option("--laser", args->laser, "laser pictures (on) or not (off)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  capture->add_option("--filter", args->filter, "the filter in front of the lens")
      ->check(CLI::IsMember({"open", "closed"}))
      ->capture_default_str();
  capture->add_option("--timeout-ms", args->timeout_ms, "longest wait for one picture (0: the rig's)")
      ->check(CLI::Range(0, 600000));
  capture->add_flag("--force", args->force, "write into an existing, non-empty --out folder");
  capture->add_flag("--quiet", args->quiet, "no progress bar");
  capture->callback([args, &run] { run = [args] { return RunCapture(*args); }; });
}

}  // namespace colorscan::app::cli
