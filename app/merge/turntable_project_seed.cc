#include "app/merge/turntable_project_seed.h"

#include <filesystem>

#include "core/calibration/calibration_file.h"
#include "core/log/session_log.h"

namespace colorscan::app {

std::optional<core::TurntableSeed> TurntableSeedOfProject(const std::string& calibration_path,
                                                          const std::vector<FrameRecord>& records) {
  std::vector<int> steps;
  for (const FrameRecord& r : records) {
    if (!r.turntable_step) return std::nullopt;
    steps.push_back(*r.turntable_step);
  }
  if (steps.empty() || calibration_path.empty() || !std::filesystem::exists(calibration_path)) return std::nullopt;
  const core::Calibration calibration = core::ReadCalibration(calibration_path);
  if (!calibration.turntable) {
    core::log::Info("merge: the frames have turntable steps but " + calibration_path +
                    " has no turntable axis (calibrate turntable): the frames are registered by their features");
    return std::nullopt;
  }
  core::log::Info("merge: the frames' poses are seeded by the turntable axis of " + calibration_path);
  return core::SeedFromTurntable(*calibration.turntable, steps);
}

}  // namespace colorscan::app
