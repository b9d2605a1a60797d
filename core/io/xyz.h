#pragma once
// Point clouds as text, one point a line: XYZ ("x y z r g b", space separated, as MeshLab and
// CloudCompare read it) and CSV (a header line "x_mm,y_mm,z_mm,red,green,blue[,nx,ny,nz]",
// then comma-separated values). Colors are 0..255; faces are not kept.

#include <string>
#include <string_view>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

enum class XyzStyle { kSpaces, kCsv };

// Writes atomically. Throws RuntimeError.
void WriteXyz(const std::string& path, const PointCloud& cloud, XyzStyle style);

// Reads either style: separators are spaces, tabs, commas or semicolons; lines starting with
// '#' or '//' are comments; a first line of words is a header naming the columns (x, y, z,
// red/r, green/g, blue/b, nx, ny, nz, with or without a "_mm" suffix); without one the columns
// are x y z [r g b [nx ny nz]]. Throws InputError naming the file and the line.
PointCloud ReadXyz(const std::string& path);
PointCloud ReadXyzBytes(std::string_view bytes, const std::string& path);

}  // namespace colorscan::core
