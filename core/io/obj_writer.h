#pragma once
// Writing Wavefront OBJ with its MTL: vertices with colors ("v x y z r g b", colors 0..1, the
// extension MeshLab, CloudCompare and Blender read), normals ("vn") when known, triangles
// ("f a//a ..."), and a material file beside it (NAME.mtl, white diffuse, so a reader that
// ignores vertex colors still shades the model). A cloud without faces is written as vertices
// only. Units are not part of OBJ: a comment says "units: mm".

#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

// Writes OUT.obj and OUT.mtl (same stem) atomically. Throws RuntimeError.
void WriteObj(const std::string& path, const PointCloud& cloud);

}  // namespace colorscan::core
