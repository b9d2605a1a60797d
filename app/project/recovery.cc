#include "app/project/recovery.h"

#include <filesystem>

#include "core/common/errors.h"
#include "core/io/ply.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

void RemovePartialFiles(const std::string& dir, RecoveryReport& report) {
  for (const char* sub : {"", "frames", "raw"}) {
    const fs::path folder = fs::path(dir) / sub;
    std::error_code error;
    if (!fs::is_directory(folder, error)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && name.find(".partial-") != std::string::npos) {
        fs::remove(entry.path(), error);
        report.removed_files.push_back((fs::path(sub) / name).string());
      }
    }
  }
}

void CheckListedFrames(const std::string& dir, const ProjectManifest& m) {
  for (const FrameRecord& f : m.frames) {
    const std::string path = dir + "/" + f.file;
    if (!fs::exists(path))
      throw core::InputError(dir + "/project.json: frame " + std::to_string(f.index) + " names " + f.file +
                             ", which is missing");
    if (!f.raw_file.empty() && !fs::exists(dir + "/" + f.raw_file))
      throw core::InputError(dir + "/project.json: frame " + std::to_string(f.index) + " names " + f.raw_file +
                             ", which is missing");
  }
}

// The frame after the last listed one, if its point file made it to disk.
bool AdoptNextFrame(const std::string& dir, ProjectManifest& m, RecoveryReport& report) {
  const int index = m.frames.empty() ? 0 : m.frames.back().index + 1;
  const std::string file = FrameFileName(index);
  if (!fs::exists(dir + "/" + file)) return false;
  FrameRecord record;
  record.index = index;
  record.file = file;
  record.points = core::ReadPly(dir + "/" + file).size();  // a damaged file is an InputError here
  if (!m.frames.empty()) {  // the rest of its metadata: as the frame before it was scanned
    record.first_step = m.frames.back().first_step;
    record.step_count = m.frames.back().step_count;
    record.color_exposure_us = m.frames.back().color_exposure_us;
    record.laser_exposure_us = m.frames.back().laser_exposure_us;
  }
  if (fs::exists(dir + "/" + RawFileName(index))) record.raw_file = RawFileName(index);
  m.frames.push_back(record);
  report.adopted_frames.push_back(index);
  return true;
}

// Raw pictures of a frame whose points never reached the disk: the frame is absent, and so
// must they be.
void RemoveOrphanRawFiles(const std::string& dir, const ProjectManifest& m, RecoveryReport& report) {
  const fs::path raw = fs::path(dir) / "raw";
  std::error_code error;
  if (!fs::is_directory(raw, error)) return;
  for (const auto& entry : fs::directory_iterator(raw)) {
    const std::string relative = "raw/" + entry.path().filename().string();
    bool listed = false;
    for (const FrameRecord& f : m.frames) listed |= f.raw_file == relative;
    if (!listed) {
      fs::remove(entry.path(), error);
      report.removed_files.push_back(relative);
    }
  }
}

}  // namespace

RecoveryReport RecoverProject(const std::string& project_dir) {
  RecoveryReport report;
  if (!fs::exists(project_dir + "/project.json"))
    throw core::InputError(project_dir + ": not a project (no project.json; a scan killed before its first "
                                          "manifest leaves nothing to resume)");
  RemovePartialFiles(project_dir, report);
  ProjectManifest m = ReadManifest(project_dir);
  CheckListedFrames(project_dir, m);
  while (AdoptNextFrame(project_dir, m, report)) {
  }
  RemoveOrphanRawFiles(project_dir, m, report);
  if (!report.adopted_frames.empty() || m.read_from_version != ProjectManifest::kVersion) {
    WriteManifest(project_dir, m);
    report.manifest_rewritten = true;
  }
  report.manifest = m;
  return report;
}

}  // namespace colorscan::app
