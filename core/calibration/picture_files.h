#pragma once
// Photographs for calibrating from files (`calibrate camera --images DIR`): PNG or JPEG of any
// size, read as RGB.

#include <string>
#include <vector>

#include "core/image/image.h"

namespace colorscan::core {

// The .png/.jpg/.jpeg files of a folder (any case), sorted by name. Throws InputError when the
// folder does not exist or holds none.
std::vector<std::string> ListPictureFiles(const std::string& directory);
// Throws InputError naming the file when it cannot be read as a picture.
Image8 ReadPictureRgb(const std::string& path);

}  // namespace colorscan::core
