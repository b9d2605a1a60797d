#pragma once
// Putting a model into the frame its user wants on export: re-centred (the middle of its
// bounding box over the ground at the origin, its lowest point on the ground) and turned so
// that the chosen axis points up. colorscan's world frame (the calibration target's) has +z
// up; MeshLab, Blender's glTF/OBJ importers and most game tools expect +y up.

#include <string>

#include <limits>

#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

enum class UpAxis { kZ, kY };

struct ModelFrameOptions {
  bool recenter = true;   // move the model as described above
  UpAxis up = UpAxis::kZ; // which output axis points up (world +z)
};

// out_from_world for `cloud` under `options` (a rotation about x for +y up, then the shift).
Eigen::Isometry3f ModelFrameTransform(const PointCloud& cloud, const ModelFrameOptions& options);

// Applies it to positions and normals in place.
void ToModelFrame(PointCloud& cloud, const ModelFrameOptions& options);

}  // namespace colorscan::core
