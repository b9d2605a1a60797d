#pragma once
// Scanning frames on a rig (docs ARCHITECTURE.md, "The data flow of one frame"): for each
// frame the object is placed, the color picture is taken (laser off, filter open), then one
// laser picture per step of the sweep (filter closed), each turned into points at once.
// The laser is on only while a laser picture is being taken, on every path out.

#include <functional>
#include <string>

#include "app/project/project.h"
#include "core/calibration/calibration.h"
#include "core/common/progress.h"
#include "core/frame/organized_frame.h"
#include "core/pipeline/frame_pipeline.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct FrameScanOptions {
  core::FramePipelineOptions pipeline;
  int step_stride = 1;  // 1: every step of the sweep; 2: every other (a quicker, coarser frame)
  std::chrono::milliseconds grab_timeout{2000};
  // Called with each picture as it is taken (for keeping raw pictures); may be empty.
  std::function<void(const hw::Picture&)> on_color_picture;
  std::function<void(int step, const hw::Picture&)> on_laser_picture;
};

// Scans the frame the object is placed for now. Returns the organized frame; when cancelled,
// returns what it has with `*cancelled` set.
core::OrganizedFrame ScanFrame(hw::Rig& rig, const core::Calibration& calibration, const FrameScanOptions& options,
                               core::Progress& progress, bool* cancelled);

struct ScanOptions {
  int frames = 1;
  std::string project_dir;
  FrameScanOptions frame;
  // Resuming (`scan --resume`): the frames before this one are already in the project, whose
  // manifest (recovered, app/project/recovery.h) is carried on; nothing else is rewritten.
  int first_frame = 0;
  // Kept in the manifest so a resume carries on exactly; `plan.frames` is set from `frames`.
  ScanPlan plan;
};

struct ScanResult {
  ProjectManifest manifest;
  bool cancelled = false;
};

// Scans `frames` frames into the project folder (which must already exist): the calibration
// copy, one PLY per frame, the manifest after each frame, and for simulated rigs the ground
// truth. Throws core::RuntimeError on a device failure; completed frames stay on disk.
ScanResult ScanProject(hw::Rig& rig, const core::Calibration& calibration, const std::string& rig_name,
                       const std::string& calibration_source, const ScanOptions& options, core::Progress& progress);

}  // namespace colorscan::app
