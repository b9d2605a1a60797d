#pragma once
// The colored triangle mesh of issue 5, step 6: a truncated signed distance field (Curless and
// Levoy, SIGGRAPH 1996) over a sparse voxel hash (only voxels within the truncation band of
// the surface exist, so 0.25-0.5 mm voxels fit in memory), integrated from oriented, colored
// points (the fused cloud: each point writes n . (x - p) into the voxels of its footprint,
// weighted by the distance across its normal), and its zero iso-surface extracted by marching
// tetrahedra on the Kuhn triangulation of the voxel grid (six tetrahedra per cell): one vertex
// per crossed tetrahedron edge, every mesh edge shared by at most two triangles.

#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct TsdfOptions {
  float voxel_mm = 0.4f;          // edge of a voxel
  float truncation_voxels = 2.5f; // the band on each side of the surface, in voxels
  // Voxels with less integrated weight count as unseen (no surface there). Past the last points
  // of a frame the footprint's Gaussian tail is all a voxel gets: at 0.3 the mesh ended about a
  // voxel short of that rim (5-frame project: coverage 0.9912); at 0.15 it reaches it (0.9954)
  // with the vertices' RMS at 0.045 mm (0.042 before; docs/merging.md, "The mesh").
  float min_weight = 0.15f;
  float footprint_voxels = 2.0f;  // a point writes voxels this far across its normal (Gaussian weight, sigma = footprint / 1.5)
  std::string Validate() const;   // empty when valid, else names the bad field
};

// The cloud needs normals (pointing out of the surface) and is in one frame (the model's).
// Returns a mesh with per-vertex colors when the cloud has colors; faces counter-clockwise seen
// from outside.
TriangleMesh IntegrateAndExtract(const PointCloud& cloud, const TsdfOptions& options = {});

}  // namespace colorscan::core
