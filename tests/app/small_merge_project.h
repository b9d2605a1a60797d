#pragma once
// The test suite's small merge project, shared by test_merge_end_to_end and test_merge_mesh:
// `sim:ideal`, seed 3, frames 0-4 upright and 5-6 flipped over (hardware/sim/sim_world.cc),
// every third laser step, scanned with the true calibration. Its ground truth is moved out of
// the project (no processing may read it) to ROOT/ground_truth.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/common/progress.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::testing_support {

constexpr int kSmallMergeProjectFrames = 7;

// A fresh ROOT (named after `name` and this process, so parallel tests never share it) holding
// ROOT/project and ROOT/ground_truth; returns ROOT.
inline std::string ScanSmallMergeProject(const std::string& name) {
  namespace fs = std::filesystem;
  const std::string root = (fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(root);
  const std::string project = root + "/project";
  app::PrepareOutputDirectory(project, false);
  hw::Rig rig = hw::OpenRig("sim:ideal", {"", 3});
  app::ScanOptions scan;
  scan.frames = kSmallMergeProjectFrames;
  scan.project_dir = project;
  scan.frame.step_stride = 3;
  core::SilentProgress progress;
  app::ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal", "simulator truth", scan, progress);
  fs::rename(project + "/ground_truth", root + "/ground_truth");
  return root;
}

// The project's frames as the scan wrote them (world coordinates).
inline std::vector<core::PointCloud> ReadProjectFrames(const std::string& project, int frames) {
  std::vector<core::PointCloud> out;
  for (int f = 0; f < frames; ++f) out.push_back(core::ReadPly(project + "/" + app::FrameFileName(f)));
  return out;
}

}  // namespace colorscan::testing_support
