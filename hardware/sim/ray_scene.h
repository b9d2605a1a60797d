#pragma once
// The simulator's scene for ray casting: triangle meshes and exact spheres, in world
// coordinates (mm). Embree finds which primitive a ray hits; the hit is then recomputed in
// double precision on that primitive, so depths are exact to about 1e-9 mm rather than to
// float precision (the simulator must be far more exact than the scanner it simulates).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"
#include "hardware/sim/sim_gloss.h"

namespace colorscan::hw::sim {

struct SurfaceHit {
  bool hit = false;
  double t = 0;                     // along the ray, in units of the ray's direction
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, geometric, facing the ray origin
  int surface = -1;                 // as returned by Add*
  Eigen::Vector3d albedo = Eigen::Vector3d::Zero();  // linear reflectance per RGB channel
  Gloss gloss;                      // matt unless the surface was given gloss (sim_gloss.h)
};

class RayScene {
 public:
  RayScene();
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Surfaces are copied; colors are sRGB (vertex colors interpolated across each triangle).
  int AddMesh(const core::TriangleMesh& mesh_in_world);
  int AddSphere(const Eigen::Vector3d& center_mm, double radius_mm, core::Rgb8 color);
  // Gloss of a surface already added: one value for all of it (mesh or sphere), or one per
  // vertex of a mesh (interpolated across each triangle like its colours).
  void SetUniformGloss(int surface, const Gloss& gloss);
  void SetVertexGloss(int surface, const std::vector<Gloss>& per_vertex);
  void Commit();  // after the last Add, before the first ray

  SurfaceHit Intersect(const Eigen::Vector3d& origin_mm, const Eigen::Vector3d& direction) const;
  // True when something lies strictly between the two points.
  bool Occluded(const Eigen::Vector3d& from_mm, const Eigen::Vector3d& to_mm) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colorscan::hw::sim
