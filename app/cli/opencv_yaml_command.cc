// `colorscan-cli calibrate export-opencv|import-opencv`: the camera part of CAL.json as OpenCV
// FileStorage YAML and back (docs/calibration.md, core/calibration/opencv_yaml.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/opencv_yaml.h"
#include "core/common/errors.h"

namespace colorscan::app::cli {
namespace {

struct YamlArguments {
  std::string input;
  std::string calibration;  // import: an existing CAL.json whose camera part is replaced
  std::string out;
};

void CheckOutFile(const std::string& out, const std::string& input) {
  namespace fs = std::filesystem;
  CheckOut(out);
  if (fs::exists(out) && fs::exists(input) && fs::equivalent(out, input))
    throw core::InputError("--out " + out + ": is the input file; write to another file");
}

int Export(const YamlArguments& a) {
  const core::Calibration calibration = core::ReadCalibration(a.input);
  CheckOutFile(a.out, a.input);
  core::WriteOpenCvYaml(a.out, calibration.camera, calibration.camera_rms_px);
  std::cout << "wrote the camera of " << a.input << " (" << calibration.camera.width_px << "x"
            << calibration.camera.height_px << ") to " << a.out << " as OpenCV FileStorage YAML\n";
  return 0;
}

int Import(const YamlArguments& a) {
  double rms_px = 0;
  const core::CameraIntrinsics camera = core::ReadOpenCvYaml(a.input, &rms_px);
  CheckOutFile(a.out, a.input);
  core::Calibration calibration;
  if (!a.calibration.empty()) {
    calibration = core::ReadCalibration(a.calibration);
    if (calibration.camera.width_px != camera.width_px || calibration.camera.height_px != camera.height_px)
      throw core::InputError(a.input + ": it is for a " + std::to_string(camera.width_px) + "x" +
                             std::to_string(camera.height_px) + " camera, --calibration " + a.calibration + " for a " +
                             std::to_string(calibration.camera.width_px) + "x" +
                             std::to_string(calibration.camera.height_px) + " one");
  }
  calibration.camera = camera;
  calibration.camera_rms_px = rms_px;
  core::WriteCalibration(a.out, calibration);
  std::cout << "wrote " << a.out << " with the camera of " << a.input
            << (a.calibration.empty() ? " (camera only; next: calibrate laser)\n" : "\n");
  return 0;
}

}  // namespace

void AddOpenCvYamlCommands(CLI::App& calibrate, Runner& run) {
  auto args = std::make_shared<YamlArguments>();
  CLI::App* out = calibrate.add_subcommand("export-opencv", "Write the camera part of CAL.json as OpenCV FileStorage YAML");
  out->add_option("calibration", args->input, "CAL.json")->required();
  out->add_option("--out", args->out, "cam.yml to write")->required();
  out->callback([args, &run] { run = [args] { return Export(*args); }; });

  CLI::App* in = calibrate.add_subcommand("import-opencv", "Make CAL.json's camera part from an OpenCV FileStorage YAML");
  in->add_option("yaml", args->input, "cam.yml (camera_matrix, distortion_coefficients, image_width/height)")->required();
  in->add_option("--calibration", args->calibration, "CAL.json whose camera part is replaced (else a camera-only file)");
  in->add_option("--out", args->out, "CAL.json to write")->required();
  in->callback([args, &run] { run = [args] { return Import(*args); }; });
}

}  // namespace colorscan::app::cli
