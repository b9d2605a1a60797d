#include "core/log/library_versions.h"

#include <zlib.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <spdlog/version.h>

namespace colorscan::core {
namespace {

std::string Dotted(int major, int minor, int patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace

VersionList CoreLibraryVersions() {
  VersionList v;
#ifdef __clang__
  v.emplace_back("compiler", "clang " __clang_version__);
#else
  v.emplace_back("compiler", "GCC " __VERSION__);
#endif
  v.emplace_back("Eigen", Dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION));
  v.emplace_back("OpenCV", cv::getVersionString());  // the library loaded, not only its headers
  v.emplace_back("nlohmann-json", Dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                         NLOHMANN_JSON_VERSION_PATCH));
  v.emplace_back("spdlog", Dotted(SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH));
  v.emplace_back("zlib", zlibVersion());
  return v;
}

}  // namespace colorscan::core
