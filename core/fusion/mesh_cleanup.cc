#include "core/fusion/mesh_cleanup.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "core/common/errors.h"
#include "core/fusion/mesh_topology.h"

namespace colorscan::core {
namespace {

std::uint64_t EdgeKey(std::int32_t a, std::int32_t b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); }

// Keeps the faces of connected components with at least min_faces triangles.
std::size_t DropSmallComponents(TriangleMesh* mesh, std::size_t min_faces) {
  std::vector<std::int32_t> parent(mesh->vertices_mm.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& f : mesh->faces) {
    parent[find(f[1])] = find(f[0]);
    parent[find(f[2])] = find(f[0]);
  }
  std::unordered_map<std::int32_t, std::size_t> size;
  for (const auto& f : mesh->faces) ++size[find(f[0])];
  std::vector<std::array<std::int32_t, 3>> kept;
  std::size_t dropped = 0;
  for (const auto& [root, count] : size) dropped += count < min_faces;
  for (const auto& f : mesh->faces)
    if (size[find(f[0])] >= min_faces) kept.push_back(f);
  mesh->faces = std::move(kept);
  return dropped;
}

// Fan-fills a loop around a new vertex at its centroid (colors averaged).
void FillLoop(TriangleMesh* mesh, const std::vector<std::int32_t>& loop) {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(), color = Eigen::Vector3f::Zero();
  for (const auto v : loop) {
    centre += mesh->vertices_mm[v];
    if (!mesh->colors.empty()) color += Eigen::Vector3f(mesh->colors[v][0], mesh->colors[v][1], mesh->colors[v][2]);
  }
  centre /= float(loop.size());
  color /= float(loop.size());
  const auto c = std::int32_t(mesh->vertices_mm.size());
  mesh->vertices_mm.push_back(centre);
  if (!mesh->colors.empty()) mesh->colors.push_back({std::uint8_t(color.x()), std::uint8_t(color.y()), std::uint8_t(color.z())});
  // A boundary edge a->b runs along its face's winding; the filling face goes b->a.
  for (std::size_t k = 0; k < loop.size(); ++k) mesh->faces.push_back({loop[(k + 1) % loop.size()], loop[k], c});
}

}  // namespace

std::string MeshCleanupOptions::Validate() const {
  if (max_hole_edges < 0) return "max_hole_edges must not be negative";
  return {};
}

std::vector<std::vector<std::int32_t>> BoundaryLoops(const TriangleMesh& mesh) {
  // An edge of exactly one face lies on the boundary. Counted without direction: where two
  // neighbouring faces disagree in winding, their shared edge runs the same way in both and is
  // still no boundary (filling it would give it a third face).
  const auto undirected = [](std::int32_t a, std::int32_t b) { return EdgeKey(std::min(a, b), std::max(a, b)); };
  std::unordered_map<std::uint64_t, int> uses;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++uses[undirected(f[k], f[(k + 1) % 3])];
  std::multimap<std::int32_t, std::int32_t> next;
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = f[k], b = f[(k + 1) % 3];
      if (uses[undirected(a, b)] == 1) next.emplace(a, b);
    }
  std::vector<std::vector<std::int32_t>> loops;
  while (!next.empty()) {
    std::vector<std::int32_t> loop;
    auto it = next.begin();
    const std::int32_t start = it->first;
    std::int32_t at = start;
    while (it != next.end()) {
      loop.push_back(at);
      const std::int32_t to = it->second;
      next.erase(it);
      if (to == start) break;
      at = to;
      it = next.find(at);
    }
    if (loop.size() >= 3) loops.push_back(loop);
  }
  return loops;
}

MeshCleanupReport CleanUpMesh(TriangleMesh* mesh, const MeshCleanupOptions& o) {
  if (const std::string bad = o.Validate(); !bad.empty()) throw InputError("mesh cleanup: " + bad);
  MeshCleanupReport report;
  report.faces_before = mesh->faces.size();
  report.components_dropped = DropSmallComponents(mesh, o.min_component_faces);
  // Sheets touching at a vertex become separate vertices: then every boundary loop is simple
  // and can be filled, and the collapses below keep the mesh manifold.
  report.vertices_split = SplitNonManifoldVertices(mesh);
  for (const auto& loop : BoundaryLoops(*mesh)) {
    // A loop through one vertex twice (two holes touching there) would give that vertex's
    // edge to the fan's centre four triangles: it stays open (after the split there is none).
    std::vector<std::int32_t> sorted = loop;
    std::sort(sorted.begin(), sorted.end());
    const bool simple = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    if (simple && (o.watertight || int(loop.size()) <= o.max_hole_edges)) {
      FillLoop(mesh, loop);
      ++report.holes_filled;
    } else {
      ++report.holes_left;
    }
  }
  if (o.target_faces > 0) DecimateManifold(mesh, o.target_faces);
  DropUnusedVertices(mesh);
  report.faces_after = mesh->faces.size();
  return report;
}

}  // namespace colorscan::core
