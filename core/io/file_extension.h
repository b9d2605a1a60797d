#pragma once
// A file's extension in lower case, with its dot (".ply"), or "" when it has none: how the
// readers and writers choose a format by name.

#include <string>

namespace colorscan::core {

std::string LowerCaseExtension(const std::string& path);

}  // namespace colorscan::core
