#pragma once
// One frame scanned with a given calibration (every 2nd laser step) and its surface RMS against
// the simulator's truth: the figure test_calibration_sim and test_calibration_ideal compare.

#include <filesystem>
#include <string>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/common/progress.h"
#include "core/io/ply.h"
#include "hardware/rig.h"

namespace colorscan::testing {

inline double ScanSurfaceRmsMm(hw::Rig& rig, const core::Calibration& calibration, const std::string& rig_name,
                               const std::string& dir) {
  std::filesystem::remove_all(dir);
  app::PrepareOutputDirectory(dir, false);
  app::ScanOptions options;
  options.frames = 1;
  options.project_dir = dir;
  options.frame.step_stride = 2;
  core::SilentProgress progress;
  app::ScanProject(rig, calibration, rig_name, "test", options, progress);
  const app::GroundTruth truth = app::ReadGroundTruth(dir + "/ground_truth");
  const double rms_mm = app::MeasureFrame(core::ReadPly(dir + "/frames/frame_000.ply"), truth, 0).surface_rms_mm;
  std::filesystem::remove_all(dir);
  return rms_mm;
}

}  // namespace colorscan::testing
