#pragma once
// Opening a project after a scan died at any moment (power cut, kill -9). Every file of a
// project is written atomically (temporary file, flush, rename) and a frame's files are
// complete on disk before the manifest names them, so what a crash can leave is: temporary
// "*.partial-*" files, and the files of a frame that completed after the manifest was last
// written (its raw pictures, maybe its points). Recovery removes the first, and for the
// second either adopts the frame (its point file is there: it is complete) or removes its
// leftovers (it is cleanly absent).

#include <string>
#include <vector>

#include "app/project/project.h"

namespace colorscan::app {

struct RecoveryReport {
  ProjectManifest manifest;                 // as it is on disk after recovery
  std::vector<std::string> removed_files;   // temporary files and leftovers, relative paths
  std::vector<int> adopted_frames;          // complete frames the manifest did not list yet
  bool manifest_rewritten = false;
};

// Throws core::InputError when `project_dir` has no readable manifest (naming it and why), or
// a frame the manifest lists is missing or unreadable (that is damage no scan leaves).
RecoveryReport RecoverProject(const std::string& project_dir);

}  // namespace colorscan::app
