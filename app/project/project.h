#pragma once
// The project folder (docs CLI.md, "Project"): project.json (the manifest), calibration.json,
// frames/frame_NNN.ply, and for simulated rigs ground_truth/. Every file is written atomically
// and the manifest is rewritten after each frame, so a scan that dies keeps every frame it
// completed.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace colorscan::app {

// What a scan was asked to do, kept so that `scan --resume` carries on exactly (version 2).
struct ScanPlan {
  int frames = 0;          // frames planned in all
  int step_stride = 1;     // every Nth laser step
  unsigned seed = 1;       // simulated rigs: noise and object placement
  std::string object;      // simulated rigs: the mesh put into the rig ("" = the built-in one)
  bool keep_raw = false;   // raw pictures kept for `reprocess` (docs/project-format.md)
  // Version 3: how the laser pictures were taken and read, so a resumed frame is made like the
  // others (--line-method, --laser-exposure, --laser-exposure-factors).
  std::string line_method = "gaussian";
  std::string laser_exposure = "fixed";
  std::vector<double> laser_exposure_factors = {1, 4};
  // --paint-correction (FramePipelineOptions::paint_correction): written only when on, an
  // optional field, so the manifest's version stays 3 (absent: off, as before).
  bool paint_correction = false;
};

struct FrameRecord {
  int index = 0;
  std::string file;             // relative to the project folder
  std::size_t points = 0;
  int first_step = 0, step_count = 0;
  double color_exposure_us = 0;  // the color picture's
  double laser_exposure_us = 0;  // the laser pictures' mean (auto/multi vary it; multi: the base pictures)
  double scan_seconds = 0;
  std::string raw_file;         // relative; "" when the raw pictures were not kept
  // On a rig with a turntable: the step it was sent to for this frame ("turntable_step"; an
  // optional field, older readers merge by features alone).
  std::optional<int> turntable_step;
};

struct ProjectManifest {
  // 1: the spine's layout. 2: adds "scan" (the plan) and each frame's "raw" file. Older
  // manifests are migrated forward on reading (MigrateManifest in project.cc); newer ones are
  // refused, never misread. 3: adds the plan's line_method, laser_exposure and
  // laser_exposure_factors.
  static constexpr int kVersion = 3;
  std::string rig;
  std::string calibration_file = "calibration.json";
  std::string calibration_source;  // "simulator truth" or the path it was copied from
  std::vector<FrameRecord> frames;
  ScanPlan plan;
  int read_from_version = kVersion;  // the version the file had when read (before migration)
};

// Refuses (core::InputError) an existing, non-empty folder unless `force`; creates it.
void PrepareOutputDirectory(const std::string& path, bool force);

std::string FrameFileName(int index);  // "frames/frame_007.ply"
std::string RawFileName(int index);    // "raw/frame_007.raw"
void WriteManifest(const std::string& project_dir, const ProjectManifest& manifest);
// Throws core::InputError naming the file and field.
ProjectManifest ReadManifest(const std::string& project_dir);

}  // namespace colorscan::app
