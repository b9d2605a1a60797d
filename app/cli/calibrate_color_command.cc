// `colorscan-cli calibrate color` (docs/calibration.md, "Color"): the white balance and the
// color-correction matrix from the 24-patch chart, added to an existing calibration file.
#include <filesystem>
#include <iostream>

#include "app/calibration/color_calibration.h"
#include "app/calibration/color_wizard.h"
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

// The chart wizard's engine (app/calibration/color_wizard.h), walked once: a photograph is
// loaded, or one picture taken through the rig's camera (on a simulated rig the simulator
// holds the chart in view; on a real one the engineer holds it there); a refused capture is
// the error, with its reason (move the chart and run again).
int RunColor(const ColorArguments& a) {
  if (a.rig.empty() == a.image.empty()) throw core::InputError("calibrate color: give either --rig or --image");
  core::ColorChart chart = core::ColorChartByName(a.chart);
  ColorWizard wizard(core::ReadCalibration(a.calibration), std::move(chart));
  CheckOut(a.out);
  if (!a.image.empty()) {
    wizard.Load(core::ReadPictureRgb(a.image), core::PixelFormat::kRgb8, a.image);
  } else {
    hw::Rig rig = hw::OpenRig(a.rig, {"", a.seed});
    const SimChartInView held(rig, wizard.chart());
    wizard.Capture(rig);
  }
  if (!wizard.capture().accepted)
    throw core::InputError(wizard.capture().reason + (a.rig.empty() ? "" : " (hold the whole chart in view, laser off)"));
  std::cout << ColorCalibrationReport(wizard.capture().result);
  wizard.Accept();
  wizard.Save(a.out);
  std::cout << "wrote the color calibration to " << a.out << "\n";
  return 0;
}

}  // namespace

void AddCalibrateColorCommand(CLI::App& calibrate, Runner& run) {
  auto args = std::make_shared<ColorArguments>();
  CLI::App* color = calibrate.add_subcommand("color", "White balance and color matrix from the 24-patch color chart");
  color->add_option("--rig", args->rig, "the rig whose camera photographs the chart (sim, sim:ideal: the simulator holds it in view)");
  color->add_option("--image", args->image, "a photograph (PNG/JPEG) of the chart, laser off");
  color->add_option("--chart", args->chart, "colorchecker24, or a color-chart JSON")->capture_default_str();
  color->add_option("--calibration", args->calibration, "CAL.json to add the color calibration to")->required();
  color->add_option("--seed", args->seed, "simulated rigs: noise")->capture_default_str();
  color->add_option("--out", args->out, "CAL.json to write (may be the --calibration file)")->required();
  color->callback([args, &run] { run = [args] { return RunColor(*args); }; });
}

}  // namespace colorscan::app::cli
