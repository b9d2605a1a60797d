#pragma once
// `colorscan-cli support-bundle PROJECT` (docs/reliability.md): one .tar.gz a service engineer
// can be sent, with the project's session logs, manifest, calibration, registration, the rig
// file it was scanned with, and the versions of colorscan, its libraries and the OS.

#include <string>
#include <vector>

namespace colorscan::app {

struct SupportBundleResult {
  std::string path;
  std::vector<std::string> entries;  // names inside the archive
  std::vector<std::string> missing;  // what the project should have had, and why it is absent
};

// Throws core::InputError (nothing written) when PROJECT is not a colorscan project or `out`
// exists and !overwrite; core::RuntimeError when `out` cannot be written.
SupportBundleResult WriteSupportBundle(const std::string& project_dir, const std::string& out, bool overwrite);

// "colorscan-support-NAME-YYYYMMDD-HHMMSS.tar.gz" for the project folder NAME.
std::string DefaultSupportBundleName(const std::string& project_dir);

// colorscan's version, each library's, the OS (uname, /etc/os-release), one "name: value" a line.
std::string VersionsText();

}  // namespace colorscan::app
