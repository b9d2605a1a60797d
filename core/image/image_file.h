#pragma once
// Writing and reading pictures as PNG (8-bit gray or RGB), for `capture` and its tests.

#include <string>

#include "core/image/image.h"

namespace colorscan::core {

// Written atomically (atomic_file.h); a 1- or 3-channel picture. Throws RuntimeError naming
// the path on failure, InputError on a picture of another channel count.
void WritePng(const std::string& path, const Image8& picture);

// Throws InputError naming the path when it is not a readable PNG. 1 or 3 channels (RGB order).
Image8 ReadPng(const std::string& path);

}  // namespace colorscan::core
