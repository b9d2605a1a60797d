#pragma once
// Atomic file replacement: the bytes go to a temporary file beside the target, which is
// flushed to disk and then renamed over the target. A reader sees either the old file or the
// complete new one, never a torn write (a scan killed mid-write loses nothing that was saved).

#include <string>
#include <string_view>

namespace colorscan::core {

// Throws RuntimeError naming the path when the file cannot be written.
void WriteFileAtomically(const std::string& path, std::string_view bytes);

// Reads a whole file. Throws InputError naming the path when it cannot be read.
std::string ReadWholeFile(const std::string& path);

}  // namespace colorscan::core
