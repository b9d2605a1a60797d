// `colorscan-cli calibrate camera|laser` (docs CLI.md; docs/calibration.md for the procedure).
#include <filesystem>
#include <iostream>

#include "app/calibration/calibration_report.h"
#include "app/calibration/camera_wizard.h"
#include "app/calibration/sim_calibration.h"
#include "app/calibration/sim_target_views.h"
#include "app/cli/commands.h"
#include "app/cli/planar_calibrate.h"
#include "app/cli/terminal_progress.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/picture_files.h"
#include "core/calibration/planar_target.h"
#include "core/calibration/pit_detection.h"
#include "core/calibration/target_color.h"
#include "core/common/errors.h"
#include "hardware/rig.h"

namespace colorscan::app::cli {

void CheckOut(const std::string& out) {
  const auto parent = std::filesystem::absolute(out).parent_path();
  if (!std::filesystem::is_directory(parent)) throw core::InputError("--out " + out + ": its folder does not exist");
  if (std::filesystem::is_directory(out)) throw core::InputError("--out " + out + ": is a folder, a file name is needed");
}

namespace {

struct CalibrateArguments {
  std::string rig;
  std::string images;
  std::string target = "drone";
  std::string calibration;
  std::string out;
  int views = 9;
  int stride = 1;
  int placements = 3;
  unsigned seed = 1;
  bool quiet = false;
};

core::TwoPlaneTarget Target(const std::string& spec) {
  if (core::IsPlanarTargetSpec(spec))
    throw core::InputError("--target " + spec + ": the laser is calibrated on the two-plane target (drone, or a "
                           "two-plane target JSON); planar boards serve the camera calibration");
  if (spec != "drone" && !std::filesystem::exists(spec))
    throw core::InputError("--target " + spec + ": not a known target (drone; planar targets: chessboard, charuco, "
                           "circles) and no such target JSON file");
  return core::TwoPlaneTargetByName(spec);
}


// Photographs: every picture that shows the target becomes a view; the others are named and skipped.
core::Calibration CalibrateFromImages(const CalibrateArguments& a, const core::TwoPlaneTarget& target) {
  std::vector<core::CalibrationView> views;
  std::vector<core::PitDetection> detections;
  std::vector<core::Image8> pictures;
  core::CameraCalibrationOptions options;
  for (const std::string& file : core::ListPictureFiles(a.images)) {
    core::Image8 picture = core::ReadPictureRgb(file);
    if (views.empty()) options.width_px = picture.width, options.height_px = picture.height;
    if (picture.width != options.width_px || picture.height != options.height_px)
      throw core::InputError(file + ": " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
                             ", the first picture is " + std::to_string(options.width_px) + "x" +
                             std::to_string(options.height_px) + " (one camera, one size)");
    core::PitDetection detection = core::DetectTwoPlaneTarget(picture, core::PixelFormat::kRgb8, target);
    if (!detection.accepted) {
      std::cerr << "colorscan-cli: " << file << ": skipped: " << detection.reason << "\n";
      continue;
    }
    views.push_back(ToCalibrationView(std::filesystem::path(file).filename().string(), detection, target));
    detections.push_back(std::move(detection));
    pictures.push_back(std::move(picture));
  }
  if (views.empty()) throw core::InputError("--images " + a.images + ": no picture shows the target " + target.name);
  const core::CameraCalibrationResult result = core::CalibrateCamera(views, options);
  std::cout << CameraCalibrationReport(result);
  core::Calibration calibration;
  calibration.camera = result.camera;
  calibration.camera_from_world = result.camera_from_world;
  calibration.camera_rms_px = result.rms_px;
  // The white balance from the reference photograph's plate and pits.
  calibration.color = core::MeasureColorResponse(pictures[0], core::PixelFormat::kRgb8, detections[0], target);
  return calibration;
}

int RunCamera(const CalibrateArguments& a) {
  if (a.rig.empty() == a.images.empty()) throw core::InputError("calibrate camera: give either --rig or --images");
  if (core::IsPlanarTargetSpec(a.target)) {
    CheckOut(a.out);
    return RunPlanarCameraCalibration({a.rig, a.images, a.target, a.out, a.views, a.seed});
  }
  const core::TwoPlaneTarget target = Target(a.target);
  CheckOut(a.out);
  core::Calibration calibration;
  if (!a.images.empty()) {
    calibration = CalibrateFromImages(a, target);
  } else {
    hw::Rig rig = hw::OpenRig(a.rig, {"", a.seed});
    if (!rig.simulation)
      throw core::InputError("--rig " + a.rig + ": on a real rig, calibrate in the GUI's camera wizard or from "
                             "photographs with --images DIR (docs/calibration.md)");
    if (a.views > SimCameraViewPlacementCount())
      throw core::InputError("--views " + std::to_string(a.views) + ": the two-plane target has " +
                             std::to_string(SimCameraViewPlacementCount()) + " simulated placements (1.." +
                             std::to_string(SimCameraViewPlacementCount()) + "); planar boards take up to 24");
    SimCalibrationOptions options;
    options.target = target;
    options.camera_views = a.views;
    std::cout << CameraCalibrationReport(CalibrateCameraOnSim(rig, options, &calibration));
  }
  core::WriteCalibration(a.out, calibration);
  std::cout << "wrote the camera calibration to " << a.out << " (next: calibrate laser)\n";
  return 0;
}

int RunLaser(const CalibrateArguments& a) {
  const core::TwoPlaneTarget target = Target(a.target);
  core::Calibration calibration = core::ReadCalibration(a.calibration);
  CheckOut(a.out);
  hw::Rig rig = hw::OpenRig(a.rig, {"", a.seed});
  if (!rig.simulation)
    throw core::InputError("--rig " + a.rig + ": on a real rig, calibrate the laser in the GUI's laser wizard "
                           "(docs/calibration.md)");
  if (calibration.camera.width_px != rig.camera->WidthPx() || calibration.camera.height_px != rig.camera->HeightPx())
    throw core::InputError("--calibration " + a.calibration + ": it is for a " +
                           std::to_string(calibration.camera.width_px) + "x" +
                           std::to_string(calibration.camera.height_px) + " camera, the rig's is " +
                           std::to_string(rig.camera->WidthPx()) + "x" + std::to_string(rig.camera->HeightPx()));
  SimCalibrationOptions options;
  options.target = target;
  options.laser_step_stride = a.stride;
  options.laser_placements = a.placements;
  TerminalProgress progress(a.quiet);
  CancelOnSignal cancel_on_signal(progress);
  core::LaserPlaneCalibrationResult result;
  if (!CalibrateLaserOnSim(rig, options, progress, &calibration, &result)) {
    std::cerr << "colorscan-cli: interrupted: laser off, nothing written\n";
    return 130;
  }
  std::cout << LaserCalibrationReport(result);
  std::cout << FilterShiftReport(calibration);
  core::WriteCalibration(a.out, calibration);
  std::cout << "wrote the camera and laser calibration to " << a.out << "\n";
  return 0;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, Runner& run) {
  auto args = std::make_shared<CalibrateArguments>();
  CLI::App* calibrate = app.add_subcommand("calibrate", "Calibrate the camera, then the laser planes");
  calibrate->require_subcommand(1);

  CLI::App* camera = calibrate->add_subcommand("camera", "Camera calibration on the two-plane target or a planar board");
  camera->add_option("--rig", args->rig, "sim or sim:ideal (the simulator places the target for each view)");
  camera->add_option("--images", args->images, "a folder of photographs (PNG/JPEG) of the target");
  camera->add_option("--target", args->target, "drone, chessboard, charuco, circles, or a target JSON")->capture_default_str();
  camera->add_option("--views", args->views, "simulated rigs: target placements (two-plane target 1..12, planar board 2..24)")->check(CLI::Range(1, 24))->capture_default_str();
  camera->add_option("--seed", args->seed, "simulated rigs: noise")->capture_default_str();
  camera->add_option("--out", args->out, "CAL.json to write")->required();
  camera->callback([args, &run] { run = [args] { return RunCamera(*args); }; });

  CLI::App* laser = calibrate->add_subcommand("laser", "Laser plane calibration (section 4.2) on the two-plane target");
  laser->add_option("--rig", args->rig, "sim or sim:ideal")->required();
  laser->add_option("--calibration", args->calibration, "CAL.json with the camera calibration")->required();
  laser->add_option("--target", args->target, "drone, or a two-plane target JSON")->capture_default_str();
  laser->add_option("--stride", args->stride, "use every Nth laser step (1 = all)")->check(CLI::Range(1, 64))->capture_default_str();
  laser->add_option("--placements", args->placements, "simulated rigs: target placements swept")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  laser->add_option("--seed", args->seed, "simulated rigs: noise")->capture_default_str();
  laser->add_option("--out", args->out, "CAL.json to write (may be the --calibration file)")->required();
  laser->add_flag("--quiet", args->quiet, "no progress bar");
  laser->callback([args, &run] { run = [args] { return RunLaser(*args); }; });
  AddCalibrateColorCommand(*calibrate, run);
  AddOpenCvYamlCommands(*calibrate, run);
  AddCalibrateTurntableCommand(*calibrate, run);
}

}  // namespace colorscan::app::cli
