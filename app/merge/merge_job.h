#pragma once
// The merge job (docs CLI.md, "merge"): reads a project's frames, registers them
// (core/registration), writes PROJECT/registration.json, fuses the registered frames into one
// colored model (core/fusion) and writes it. Needs only project.json's frame list and the frame
// files; the calibration, when present, gives each frame's camera centre (normal orientation,
// color weights by viewing angle).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/fusion/cloud_fusion.h"
#include "core/fusion/mesh_cleanup.h"
#include "core/fusion/sparse_tsdf.h"
#include "core/registration/frame_registration.h"

namespace colorscan::app {

struct MergeResult;

struct MergeOptions {
  std::string project_dir;
  std::vector<int> frames;           // indexes into project.json's frame list to merge; empty: all
  std::string model_path;            // empty: PROJECT/model.ply
  std::string mesh_path;             // empty: no mesh
  bool allow_unregistered = false;   // true: frames that do not register are left out (else RuntimeError)
  core::FrameRegistrationOptions registration;
  core::CloudFusionOptions fusion;
  core::TsdfOptions mesh;               // used when mesh_path is given
  core::MeshCleanupOptions mesh_cleanup;
  // Called (on the merging thread) once the frames' poses are found, before fusion: the GUI
  // shows the frames moving into place while the model is fused.
  std::function<void(const MergeResult&)> on_registered;
  // Frames (indexes into `frames`, i.e. the merge's order) whose automatic pose is not used:
  // they are registered with the others (their pairs still help place them), then left
  // unplaced for the user to align by hand (app/merge/manual_alignment.h), e.g. a frame the
  // merge placed wrongly. Frame 0 of the merge defines the model frame and cannot be one.
  std::vector<int> place_by_hand;
  // Seed the poses from the turntable (turntable_project_seed.h) where the project allows it.
  bool use_turntable = true;
};

struct MergeResult {
  core::FrameRegistrationResult registration;  // poses, per-frame figures, pairs
  std::vector<std::string> frame_files;        // as in project.json
  std::size_t model_points = 0, input_points = 0;
  std::string model_path, registration_path, mesh_path;
  std::size_t mesh_faces = 0;
  core::MeshCleanupReport mesh_report;
  double seconds_register = 0, seconds_fuse = 0, seconds_mesh = 0;
  bool cancelled = false;
  std::optional<Eigen::Vector3d> camera_centre_mm;  // world coordinates, when the project has a calibration
};

// Throws core::InputError for a missing/bad project or frame file or a frame index out of range
// (nothing written), and
// core::RuntimeError when a frame cannot be registered and !allow_unregistered (then
// registration.json and the model of the registered frames have been written, and the message
// names the frames).
MergeResult RunMerge(const MergeOptions& options, core::Progress& progress);

// The registered frames of `result` fused into one model (what RunMerge writes).
core::CloudFusionResult FuseRegistered(const MergeResult& result, const core::CloudFusionOptions& fusion);

// registration.json (docs CLI.md): per frame its file, whether it registered, model_from_frame
// and its RMS; plus the pairs that became edges.
void WriteRegistrationJson(const std::string& path, const MergeResult& result);

}  // namespace colorscan::app
