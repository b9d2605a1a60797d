#include "core/fusion/mesh_cleanup.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "core/common/errors.h"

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

// Vertex clustering on a grid of `cell_mm`: one vertex per occupied cell (the mean), faces that
// collapse dropped.
TriangleMesh Cluster(const TriangleMesh& mesh, float cell_mm) {
  std::unordered_map<std::uint64_t, std::int32_t> slot;
  std::vector<std::int32_t> remap(mesh.vertices_mm.size());
  std::vector<Eigen::Vector3f> sum;
  std::vector<Eigen::Vector3f> color;
  std::vector<int> count;
  for (std::size_t i = 0; i < mesh.vertices_mm.size(); ++i) {
    const Eigen::Vector3f& p = mesh.vertices_mm[i];
    auto cell = [&](float x) { return std::uint64_t(std::int64_t(std::floor(x / cell_mm)) + (1 << 20)) & 0x1FFFFF; };
    const auto [it, added] = slot.try_emplace((cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z()), std::int32_t(sum.size()));
    if (added) sum.push_back(Eigen::Vector3f::Zero()), color.push_back(Eigen::Vector3f::Zero()), count.push_back(0);
    sum[it->second] += p;
    if (!mesh.colors.empty()) color[it->second] += Eigen::Vector3f(mesh.colors[i][0], mesh.colors[i][1], mesh.colors[i][2]);
    ++count[it->second];
    remap[i] = it->second;
  }
  TriangleMesh out;
  for (std::size_t k = 0; k < sum.size(); ++k) {
    out.vertices_mm.push_back(sum[k] / float(count[k]));
    if (!mesh.colors.empty()) {
      const Eigen::Vector3f c = color[k] / float(count[k]);
      out.colors.push_back({std::uint8_t(c.x()), std::uint8_t(c.y()), std::uint8_t(c.z())});
    }
  }
  std::unordered_map<std::uint64_t, bool> seen;
  for (const auto& f : mesh.faces) {
    std::array<std::int32_t, 3> g = {remap[f[0]], remap[f[1]], remap[f[2]]};
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    out.faces.push_back(g);
  }
  return out;
}

void DropUnusedVertices(TriangleMesh* mesh) {
  std::vector<std::int32_t> remap(mesh->vertices_mm.size(), -1);
  TriangleMesh out;
  for (auto& f : mesh->faces)
    for (auto& v : f) {
      if (remap[v] < 0) {
        remap[v] = std::int32_t(out.vertices_mm.size());
        out.vertices_mm.push_back(mesh->vertices_mm[v]);
        if (!mesh->colors.empty()) out.colors.push_back(mesh->colors[v]);
      }
      v = remap[v];
    }
  out.faces = std::move(mesh->faces);
  *mesh = std::move(out);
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
  if (o.target_faces > 0 && mesh->faces.size() > o.target_faces) {
    // Mean edge length sets the first cell; grow it until the mesh is small enough.
    double edge = 0;
    for (const auto& f : mesh->faces) edge += (mesh->vertices_mm[f[0]] - mesh->vertices_mm[f[1]]).norm();
    float cell = float(edge / double(mesh->faces.size())) * std::sqrt(float(mesh->faces.size()) / float(o.target_faces));
    TriangleMesh smaller = Cluster(*mesh, cell);
    while (smaller.faces.size() > o.target_faces) smaller = Cluster(*mesh, cell *= 1.15f);
    *mesh = std::move(smaller);
  }
  for (const auto& loop : BoundaryLoops(*mesh)) {
    // A loop through one vertex twice (two holes touching there) would give that vertex's
    // edge to the fan's centre four triangles: it stays open.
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
  DropUnusedVertices(mesh);
  report.faces_after = mesh->faces.size();
  return report;
}

}  // namespace colorscan::core
