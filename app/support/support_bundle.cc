#include "app/support/support_bundle.h"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "app/project/project.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/tar_gz.h"
#include "core/log/library_versions.h"
#include "hardware/library_versions.h"
#include "hardware/sim/sim_rig_config.h"

#ifndef COLORSCAN_VERSION
#error "COLORSCAN_VERSION is set by app/CMakeLists.txt"
#endif

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

std::string UtcNow(const char* format) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[40];
  std::strftime(text, sizeof text, format, &utc);
  return text;
}

std::string OsRelease() {
  std::ifstream in("/etc/os-release");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("PRETTY_NAME=", 0) == 0) {
      std::string name = line.substr(12);
      if (name.size() >= 2 && name.front() == '"') name = name.substr(1, name.size() - 2);
      return name;
    }
  return "unknown (no /etc/os-release)";
}

std::string FolderName(const std::string& dir) {
  const fs::path path = fs::absolute(dir).lexically_normal();
  const std::string name = (path.has_filename() ? path : path.parent_path()).filename().string();
  return name.empty() ? "project" : name;
}

class Bundle {
 public:
  explicit Bundle(std::string root) : root_(std::move(root)) {}
  void AddFile(const fs::path& file, const std::string& name, const std::string& why_needed) {
    std::error_code error;
    if (!fs::is_regular_file(file, error)) {
      result.missing.push_back(name + ": " + file.string() + " not found (" + why_needed + ")");
      return;
    }
    Add(name, core::ReadWholeFile(file.string()));
  }
  void Add(const std::string& name, std::string contents) {
    entries.push_back({root_ + "/" + name, std::move(contents)});
    result.entries.push_back(entries.back().name);
  }
  std::vector<core::TarEntry> entries;
  SupportBundleResult result;

 private:
  std::string root_;
};

// The rig as the scan named it: a rig file (as given, or beside the project), or a built-in rig.
void AddRig(Bundle& bundle, const std::string& rig, const fs::path& project) {
  if (rig == "sim" || rig == "sim:ideal") {
    bundle.Add("rig/sim-default.json", hw::sim::DefaultSimRigJson());
    return;
  }
  if (fs::path(rig).extension() != ".json") {
    bundle.Add("rig/rig.txt", "rig: " + rig + " (a rig without a file)\n");
    return;
  }
  const fs::path beside = project / fs::path(rig).filename();
  bundle.AddFile(fs::exists(rig) ? fs::path(rig) : beside, "rig/" + fs::path(rig).filename().string(),
                 "the rig file the project was scanned with");
}

void AddLogs(Bundle& bundle, const fs::path& logs) {
  std::error_code error;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(logs, error))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) bundle.AddFile(file, "logs/" + file.filename().string(), "a session log");
  if (files.empty()) bundle.result.missing.push_back("logs/: no session logs in " + logs.string());
}

std::string Readme(const std::string& project, const SupportBundleResult& r) {
  std::string text = "colorscan support bundle of " + project + ", made " + UtcNow("%Y-%m-%dT%H:%M:%SZ") + "\n";
  text += "Logs: one per session that wrote into the project (scan, resume, merge), UTC times.\n";
  for (const std::string& m : r.missing) text += "missing: " + m + "\n";
  return text;
}

}  // namespace

std::string VersionsText() {
  std::string text = "colorscan: " COLORSCAN_VERSION "\n";
  for (const auto& list : {core::CoreLibraryVersions(), hw::HardwareLibraryVersions()})
    for (const auto& [name, version] : list) text += name + ": " + version + "\n";
  utsname u{};
  if (uname(&u) == 0)
    text += std::string("kernel: ") + u.sysname + " " + u.release + " " + u.version + " " + u.machine + "\n";
  text += "os: " + OsRelease() + "\n";
  return text;
}

std::string DefaultSupportBundleName(const std::string& project_dir) {
  return "colorscan-support-" + FolderName(project_dir) + "-" + UtcNow("%Y%m%d-%H%M%S") + ".tar.gz";
}

SupportBundleResult WriteSupportBundle(const std::string& project_dir, const std::string& out, bool overwrite) {
  const fs::path project(project_dir);
  if (!fs::is_directory(project)) throw core::InputError("PROJECT " + project_dir + ": no such folder");
  if (!fs::exists(project / "project.json"))
    throw core::InputError("PROJECT " + project_dir + ": no project.json (not a colorscan project)");
  const ProjectManifest manifest = ReadManifest(project_dir);  // InputError for a bad project.json
  if (fs::is_directory(out)) throw core::InputError("--out " + out + ": is a folder, expected a .tar.gz file");
  if (fs::exists(out) && !overwrite)
    throw core::InputError("--out " + out + ": the file exists (give --force to replace it)");

  Bundle bundle("colorscan-support-" + FolderName(project_dir));
  bundle.AddFile(project / "project.json", "project/project.json", "the manifest");
  bundle.AddFile(project / manifest.calibration_file, "project/" + manifest.calibration_file, "the calibration copy");
  if (fs::exists(project / "registration.json"))
    bundle.AddFile(project / "registration.json", "project/registration.json", "the merge's poses");
  AddRig(bundle, manifest.rig, project);
  AddLogs(bundle, project / "logs");
  bundle.Add("versions.txt", VersionsText());
  bundle.Add("README.txt", Readme(project_dir, bundle.result));
  core::WriteFileAtomically(out, core::TarGz(bundle.entries));
  bundle.result.path = out;
  return bundle.result;
}

}  // namespace colorscan::app
