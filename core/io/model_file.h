#pragma once
// Every model format colorscan reads or writes, chosen by name or by file extension
// (docs/formats.md lists what each keeps).

#include <optional>
#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

enum class ModelFormat { kPly, kPlyAscii, kObj, kStl, kStlAscii, kXyz, kCsv, kPcd };

// "ply", "ply-ascii", "obj", "stl", "stl-ascii", "xyz", "csv", "pcd"; nullopt for others.
std::optional<ModelFormat> ModelFormatNamed(const std::string& name);
std::string ModelFormatName(ModelFormat format);
// By extension (.ply, .obj, .stl, .xyz/.txt, .csv, .pcd); binary where a format has both.
std::optional<ModelFormat> ModelFormatForPath(const std::string& path);
bool CanWrite(ModelFormat format);  // PCD is read only

// Reads any supported file into a cloud (meshes keep their faces). Throws InputError.
PointCloud ReadModel(const std::string& path);

// Writes atomically. A mesh format (STL) needs faces: InputError when the cloud has none.
void WriteModel(const std::string& path, const PointCloud& cloud, ModelFormat format);

}  // namespace colorscan::core
