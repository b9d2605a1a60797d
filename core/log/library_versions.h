#pragma once
// The versions of the libraries a layer was built with and runs with, for the support bundle:
// a service engineer's first question is "which build, on which system".

#include <string>
#include <utility>
#include <vector>

namespace colorscan::core {

using VersionList = std::vector<std::pair<std::string, std::string>>;  // (library, version)

// The C++ compiler, Eigen, OpenCV, nlohmann-json, spdlog, zlib.
VersionList CoreLibraryVersions();

}  // namespace colorscan::core
