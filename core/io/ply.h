#pragma once
// PLY files (http://paulbourke.net/dataformats/ply/): binary little-endian (the default) and
// ASCII. Writing follows docs CLI.md: float x,y,z (mm), uchar red,green,blue, float nx,ny,nz,
// float curvature, float quality, int step,row, and faces as list uchar int vertex_indices,
// each only when the cloud has it. Reading accepts any well-formed PLY: ascii, binary little or
// big endian, any property order and scalar type; unknown properties and elements are skipped.

#include <string>
#include <string_view>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

enum class PlyEncoding { kBinaryLittleEndian, kAscii };

// Throws InputError naming the file and what is wrong (missing, malformed, truncated).
PointCloud ReadPly(const std::string& path);
// The same from bytes in memory; `path` only names the source in messages (the fuzz target).
PointCloud ReadPlyBytes(std::string_view bytes, const std::string& path);

// Writes atomically (a temporary file beside `path`, streamed, flushed, then renamed).
// Throws RuntimeError when the file cannot be written.
void WritePly(const std::string& path, const PointCloud& cloud,
              PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

// The mesh types share the file format.
TriangleMesh ReadPlyMesh(const std::string& path);
void WritePlyMesh(const std::string& path, const TriangleMesh& mesh,
                  PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

}  // namespace colorscan::core
