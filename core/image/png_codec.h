#pragma once
// Lossless PNG compression of 8-bit pictures in memory (zlib through OpenCV's codec), for the
// raw pictures a project keeps.

#include <string>
#include <string_view>

#include "core/image/image.h"

namespace colorscan::core {

// 1 or 3 channels; 3-channel pictures are RGB. Throws RuntimeError if the codec fails.
std::string EncodePng(const Image8& picture);
// Throws InputError naming `source` when the bytes are not a PNG of 1 or 3 8-bit channels.
Image8 DecodePng(std::string_view bytes, const std::string& source);

}  // namespace colorscan::core
