#include "app/cli/planar_calibrate.h"

#include <filesystem>
#include <iostream>

#include "app/calibration/calibration_report.h"
#include "app/calibration/sim_planar_views.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/picture_files.h"
#include "core/calibration/planar_detection.h"
#include "core/calibration/zhang_calibration.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app::cli {
namespace {

// Every photograph that shows the whole board (a ChArUco board: enough of it) becomes a view;
// the others are named with the reason and skipped.
core::CameraCalibrationResult FromPhotographs(const PlanarCalibrateArguments& a, const core::PlanarTarget& target) {
  std::vector<core::CalibrationView> views;
  core::CameraCalibrationOptions options;
  for (const std::string& file : core::ListPictureFiles(a.images)) {
    const core::Image8 picture = core::ReadPictureRgb(file);
    if (options.width_px == 0) options.width_px = picture.width, options.height_px = picture.height;
    if (picture.width != options.width_px || picture.height != options.height_px)
      throw core::InputError(file + ": " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
                             ", the first picture is " + std::to_string(options.width_px) + "x" +
                             std::to_string(options.height_px) + " (one camera, one size)");
    const std::string name = std::filesystem::path(file).filename().string();
    const core::PlanarDetection detection = core::DetectPlanarTarget(picture, core::PixelFormat::kRgb8, target, name);
    if (!detection.accepted) {
      std::cerr << "colorscan-cli: " << file << ": skipped: " << detection.reason << "\n";
      continue;
    }
    views.push_back(core::ToCalibrationView(name, detection));
  }
  if (views.size() < 2)
    throw core::InputError("--images " + a.images + ": " + std::to_string(views.size()) + " picture(s) show the board " +
                           target.name + "; at least 2 (better 10 or more, tilted differently) are needed");
  return core::CalibratePlanarCamera(views, options);
}

core::CameraCalibrationResult OnSimulatedRig(const PlanarCalibrateArguments& a, const core::PlanarTarget& target) {
  if (a.views < 2) throw core::InputError("--views " + std::to_string(a.views) + ": a planar board needs at least 2 views");
  hw::Rig rig = hw::OpenRig(a.rig, {"", unsigned(a.seed)});
  if (!rig.simulation)
    throw core::InputError("--rig " + a.rig + ": on a real rig, photograph the board and use --images DIR "
                           "(docs/calibration.md)");
  return CalibratePlanarOnSim(rig.simulation->rig(), rig.simulation->true_calibration(), target, a.views, a.seed).result;
}

}  // namespace

int RunPlanarCameraCalibration(const PlanarCalibrateArguments& a) {
  const core::PlanarTarget target = core::PlanarTargetByName(a.target);
  const core::CameraCalibrationResult result = a.images.empty() ? OnSimulatedRig(a, target) : FromPhotographs(a, target);
  std::cout << CameraCalibrationReport(result);
  core::Calibration calibration;
  calibration.camera = result.camera;
  calibration.camera_from_world = result.camera_from_world;  // the board's frame in the first view
  calibration.camera_rms_px = result.rms_px;
  core::WriteCalibration(a.out, calibration);
  std::cout << "wrote the camera calibration to " << a.out
            << " (a planar board: the world frame is the board in the first view; next: calibrate laser on the "
               "two-plane target)\n";
  return 0;
}

}  // namespace colorscan::app::cli
