#include "core/io/file_extension.h"

#include <cctype>
#include <filesystem>

namespace colorscan::core {

std::string LowerCaseExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace colorscan::core
