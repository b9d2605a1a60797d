#pragma once
// The turntable's seed of a project's merge (core/registration/turntable_seed.h): built when
// every merged frame recorded its turntable step (project.json "turntable_step") and the
// project's calibration has the turntable's axis (`calibrate turntable`).

#include <optional>
#include <string>
#include <vector>

#include "app/project/project.h"
#include "core/registration/turntable_seed.h"

namespace colorscan::app {

// None when a frame lacks its step or the calibration its axis (the merge uses features).
// `calibration_path` empty or missing: none.
std::optional<core::TurntableSeed> TurntableSeedOfProject(const std::string& calibration_path,
                                                          const std::vector<FrameRecord>& records);

}  // namespace colorscan::app
