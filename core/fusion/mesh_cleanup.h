#pragma once
// Mesh post-processing a designer needs (issue 5, step 6): small-hole filling, decimation to a
// target size, and a watertight option for printing (every boundary loop closed).

#include <cstddef>
#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct MeshCleanupOptions {
  int max_hole_edges = 40;          // boundary loops of at most this many edges are filled (0: none)
  bool watertight = false;          // fill every boundary loop, whatever its size: a closed, oriented mesh
  std::size_t target_faces = 0;     // decimate to at most this many triangles (0: keep all), keeping it manifold
  std::size_t min_component_faces = 50;  // drop floating fragments smaller than this
  std::string Validate() const;
};

struct MeshCleanupReport {
  int holes_filled = 0, holes_left = 0;  // boundary loops closed / still open
  std::size_t components_dropped = 0;
  std::size_t faces_before = 0, faces_after = 0;
  std::size_t vertices_split = 0;        // non-manifold vertices' copies added (one per extra fan)
};

// Boundary loops of a mesh: chains of edges that only one triangle uses.
std::vector<std::vector<std::int32_t>> BoundaryLoops(const TriangleMesh& mesh);

MeshCleanupReport CleanUpMesh(TriangleMesh* mesh, const MeshCleanupOptions& options = {});

}  // namespace colorscan::core
