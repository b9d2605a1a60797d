#pragma once
// Reading a triangle mesh from PLY or OBJ (chosen by the file's extension). OBJ colors come
// from vertex colors ("v x y z r g b"), else from the material's diffuse texture sampled at each
// vertex's texture coordinate, else from the material's diffuse color.

#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

// Throws InputError naming the file and what is wrong.
TriangleMesh ReadMesh(const std::string& path);
TriangleMesh ReadObj(const std::string& path);

}  // namespace colorscan::core
