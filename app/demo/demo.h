#pragma once
// The main job on the simulated rig (docs CLI.md, "demo"): scan frames of the built-in object
// as it is turned between them, write the model, its picture and a report measured against
// the simulator's ground truth. It grows with the project: calibration and merging replace the
// simulator's true calibration and the single-frame model as they land.

#include <string>

#include "core/common/progress.h"

namespace colorscan::app {

struct DemoOptions {
  std::string out_dir;
  bool quick = false;  // fewer frames, every other laser step
  bool force = false;  // write into a non-empty --out folder
};

struct DemoResult {
  int frames = 0;
  std::size_t model_points = 0;
  double surface_rms_mm = 0, color_rmse = 0;
  bool cancelled = false;
};

// Throws core::InputError for a bad --out, core::RuntimeError when the work fails.
DemoResult RunDemo(const DemoOptions& options, core::Progress& progress);

}  // namespace colorscan::app
