#pragma once
// Re-triangulating a project's frames from their kept raw pictures with another calibration
// (`colorscan-cli reprocess PROJECT --calibration CAL.json`): each frame's laser pictures are
// restored from raw/frame_NNN.raw and run through the same frame pipeline as a live scan
// (line extraction, the paper's Eq. (3), color from Table 1), replacing frames/frame_NNN.ply.

#include <string>

#include "app/project/project.h"
#include "core/calibration/calibration.h"
#include "core/common/progress.h"
#include "core/pipeline/frame_pipeline.h"

namespace colorscan::app {

struct ReprocessResult {
  ProjectManifest manifest;
  std::size_t points_before = 0, points_after = 0;
  bool cancelled = false;
};

// Checks first that every frame has its raw pictures (core::InputError naming the first that
// has not; nothing is changed). Then writes the calibration copy, each frame, the manifest,
// all atomically; an interrupted reprocess leaves whole files and may simply be run again.
ReprocessResult ReprocessProject(const std::string& project_dir, const core::Calibration& calibration,
                                 const std::string& calibration_source, const core::FramePipelineOptions& options,
                                 core::Progress& progress);

}  // namespace colorscan::app
