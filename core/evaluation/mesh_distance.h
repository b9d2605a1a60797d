#pragma once
// Exact distances from points to a triangle mesh, and the mesh's color at the closest point:
// how scans are compared with the simulator's ground truth.

#include <memory>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct ClosestPoint {
  float distance_mm = 0;
  Eigen::Vector3f point_mm = Eigen::Vector3f::Zero();
  Eigen::Vector3f color_srgb = Eigen::Vector3f::Zero();  // interpolated vertex color, 0..255
};

class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);  // the mesh must have faces
  ~MeshDistance();
  ClosestPoint Closest(const Eigen::Vector3f& query_mm) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Several meshes in one frame (e.g. the object in world coordinates and its support).
TriangleMesh MergeMeshes(const TriangleMesh& a, const TriangleMesh& b);

struct SurfaceAccuracy {
  std::size_t points = 0;
  double surface_rms_mm = 0;   // lower is better
  double surface_p95_mm = 0;
  double color_rmse = 0;       // over the three 8-bit sRGB channels, lower is better
};

// Distances of every point of `cloud` to `truth`, and color error against the true surface
// colors at the closest points (when both have colors).
SurfaceAccuracy MeasureSurfaceAccuracy(const PointCloud& cloud, const TriangleMesh& truth);

}  // namespace colorscan::core
