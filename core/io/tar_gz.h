#pragma once
// A .tar.gz written from memory (POSIX ustar entries, gzip by zlib): the support bundle's
// container, readable with `tar tzf`. Regular files only; each name at most 100 bytes.

#include <string>
#include <string_view>
#include <vector>

namespace colorscan::core {

struct TarEntry {
  std::string name;      // path inside the archive, '/'-separated, relative
  std::string contents;
};

// The gzip-compressed tar archive of `entries`, in order. Throws InputError naming an entry
// whose name is empty, absolute, contains "..", or is longer than 100 bytes.
std::string TarGz(const std::vector<TarEntry>& entries);

}  // namespace colorscan::core
