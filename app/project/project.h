#pragma once
// The project folder (docs CLI.md, "Project"): project.json (the manifest), calibration.json,
// frames/frame_NNN.ply, and for simulated rigs ground_truth/. Every file is written atomically
// and the manifest is rewritten after each frame, so a scan that dies keeps every frame it
// completed.

#include <cstddef>
#include <string>
#include <vector>

namespace colorscan::app {

struct FrameRecord {
  int index = 0;
  std::string file;             // relative to the project folder
  std::size_t points = 0;
  int first_step = 0, step_count = 0;
  double color_exposure_us = 0, laser_exposure_us = 0;
  double scan_seconds = 0;
};

struct ProjectManifest {
  static constexpr int kVersion = 1;
  std::string rig;
  std::string calibration_file = "calibration.json";
  std::string calibration_source;  // "simulator truth" or the path it was copied from
  std::vector<FrameRecord> frames;
};

// Refuses (core::InputError) an existing, non-empty folder unless `force`; creates it.
void PrepareOutputDirectory(const std::string& path, bool force);

std::string FrameFileName(int index);  // "frames/frame_007.ply"
void WriteManifest(const std::string& project_dir, const ProjectManifest& manifest);
// Throws core::InputError naming the file and field.
ProjectManifest ReadManifest(const std::string& project_dir);

}  // namespace colorscan::app
