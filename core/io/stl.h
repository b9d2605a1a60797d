#pragma once
// STL meshes (binary and ASCII). STL keeps only triangles: no colors, no shared vertices (the
// reader merges corners at identical positions back into shared vertices), no units (the
// writer says "units: mm" in the binary header and the ASCII solid name).

#include <string>
#include <string_view>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

enum class StlEncoding { kBinary, kAscii };

// Binary when the size matches 84 + 50 * the triangle count (even if it starts with "solid",
// as some exporters write), else ASCII. Throws InputError naming the file and what is wrong.
TriangleMesh ReadStl(const std::string& path);
TriangleMesh ReadStlBytes(std::string_view bytes, const std::string& path);

// Writes atomically; facet normals from the corners (counter-clockwise seen from outside).
void WriteStl(const std::string& path, const TriangleMesh& mesh, StlEncoding encoding = StlEncoding::kBinary);

}  // namespace colorscan::core
