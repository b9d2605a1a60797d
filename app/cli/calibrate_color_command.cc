// `colorscan-cli calibrate color` (docs/calibration.md, "Color"): the white balance and the
// color-correction matrix from the 24-patch chart, added to an existing calibration file.
#include <filesystem>
#include <iostream>

#include "app/calibration/color_calibration.h"
#include "app/cli/commands.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/picture_files.h"
#include "core/common/errors.h"
#include "hardware/rig.h"

namespace colorscan::app::cli {
namespace {

struct ColorArguments {
  std::string rig;
  std::string image;
  std::string chart = "colorchecker24";
  std::string calibration;
  std::string out;
  unsigned seed = 1;
};

int RunColor(const ColorArguments& a) {
  if (a.rig.empty() == a.image.empty()) throw core::InputError("calibrate color: give either --rig or --image");
  const core::ColorChart chart = core::ColorChartByName(a.chart);
  core::Calibration calibration = core::ReadCalibration(a.calibration);
  CheckOut(a.out);
  ColorCalibrationResult result;
  if (!a.image.empty()) {
    const core::Image8 picture = core::ReadPictureRgb(a.image);
    result = CalibrateColorFromPicture(picture, core::PixelFormat::kRgb8, a.image, chart, {}, &calibration);
  } else {
    hw::Rig rig = hw::OpenRig(a.rig, {"", a.seed});
    if (!rig.simulation)
      throw core::InputError("--rig " + a.rig + ": on a real rig, photograph the chart and give --image PICTURE "
                             "(docs/calibration.md, \"Color\")");
    result = CalibrateColorOnSim(rig, chart, {}, &calibration);
  }
  std::cout << ColorCalibrationReport(result);
  core::WriteCalibration(a.out, calibration);
  std::cout << "wrote the color calibration to " << a.out << "\n";
  return 0;
}

}  // namespace

void AddCalibrateColorCommand(CLI::App& calibrate, Runner& run) {
  auto args = std::make_shared<ColorArguments>();
  CLI::App* color = calibrate.add_subcommand("color", "White balance and color matrix from the 24-patch color chart");
  color->add_option("--rig", args->rig, "sim or sim:ideal (the simulator holds the chart in front of the camera)");
  color->add_option("--image", args->image, "a photograph (PNG/JPEG) of the chart, laser off");
  color->add_option("--chart", args->chart, "colorchecker24, or a color-chart JSON")->capture_default_str();
  color->add_option("--calibration", args->calibration, "CAL.json to add the color calibration to")->required();
  color->add_option("--seed", args->seed, "simulated rigs: noise")->capture_default_str();
  color->add_option("--out", args->out, "CAL.json to write (may be the --calibration file)")->required();
  color->callback([args, &run] { run = [args] { return RunColor(*args); }; });
}

}  // namespace colorscan::app::cli
