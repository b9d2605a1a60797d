#pragma once
// Reading PCD files (the Point Cloud Library's format, version 0.7): DATA ascii, binary and
// binary_compressed (LZF). Fields x y z, rgb or rgba (packed in a float or uint32 as
// 0x00RRGGBB), normal_x normal_y normal_z, curvature; other fields are skipped. Points whose
// x, y or z is not finite (the holes of an organized cloud) are left out.

#include <string>
#include <string_view>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

// Throws InputError naming the file and what is wrong.
PointCloud ReadPcd(const std::string& path);
PointCloud ReadPcdBytes(std::string_view bytes, const std::string& path);

}  // namespace colorscan::core
