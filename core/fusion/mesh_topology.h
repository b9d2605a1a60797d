#pragma once
// Mesh topology for printing (issue 5, step 6): counts of what makes a mesh non-manifold, the
// split of vertices where two sheets touch, and decimation by edge collapses that keeps the
// mesh manifold (the link condition of Dey et al., "Topology preserving edge contraction",
// 1999: an edge a-b may collapse only when the vertices adjacent to both a and b are exactly
// the apexes of the triangles on a-b).

#include <cstddef>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct MeshTopology {
  std::size_t edges_over_two_faces = 0;   // an edge of three or more triangles
  std::size_t boundary_edges = 0;         // an edge of one triangle
  std::size_t non_manifold_vertices = 0;  // a vertex whose triangles form more than one fan
  std::size_t misoriented_edges = 0;      // an edge its two triangles run the same way
  bool Closed() const { return edges_over_two_faces == 0 && boundary_edges == 0 && non_manifold_vertices == 0; }
  bool Oriented() const { return misoriented_edges == 0; }
};

MeshTopology CheckTopology(const TriangleMesh& mesh);

// Gives every vertex whose triangles form more than one fan (triangles joined through edges of
// exactly two triangles) one vertex per fan. The copies are moved a twentieth of the way to
// their fan's centre, so that two sheets no longer touch at one point. Returns the vertices
// added.
std::size_t SplitNonManifoldVertices(TriangleMesh* mesh);

// Collapses the shortest edges (into their midpoint, colors averaged) until at most
// target_faces triangles remain or no edge may collapse: only collapses that keep the mesh
// edge- and vertex-manifold (link condition; a boundary vertex never joins another boundary
// across the interior), that turn no triangle over (normal within 78 degrees of its old one)
// and leave no sliver. The input must be edge- and vertex-manifold (SplitNonManifoldVertices).
void DecimateManifold(TriangleMesh* mesh, std::size_t target_faces);

// Renumbers the vertices that faces use (colors kept with them) and drops the others.
void DropUnusedVertices(TriangleMesh* mesh);

}  // namespace colorscan::core
