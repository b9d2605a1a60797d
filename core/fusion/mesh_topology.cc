#include "core/fusion/mesh_topology.h"

#include <algorithm>
#include <numeric>
#include <queue>
#include <unordered_map>

#include <Eigen/Geometry>

namespace colorscan::core {
namespace {

std::uint64_t UndirectedKey(std::int32_t a, std::int32_t b) {
  const auto [lo, hi] = std::minmax(a, b);
  return (std::uint64_t(std::uint32_t(lo)) << 32) | std::uint32_t(hi);
}

std::unordered_map<std::uint64_t, int> FacesPerEdge(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(mesh.faces.size() * 2);
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++count[UndirectedKey(f[k], f[(k + 1) % 3])];
  return count;
}

// The faces around each vertex (compressed rows: faces of v are at [start[v], start[v + 1])).
struct VertexFaces {
  std::vector<std::size_t> start;
  std::vector<std::int32_t> faces;
  explicit VertexFaces(const TriangleMesh& mesh) : start(mesh.vertices_mm.size() + 1, 0) {
    for (const auto& f : mesh.faces)
      for (const auto v : f) ++start[std::size_t(v) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    faces.resize(start.back());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < mesh.faces.size(); ++i)
      for (const auto v : mesh.faces[i]) faces[next[std::size_t(v)]++] = std::int32_t(i);
  }
};

// The fan (0, 1, ...) of each face around vertex v, in the order of v's face list: faces join
// a fan through an edge at v that exactly two faces share. Returns the number of fans.
int FansAt(const TriangleMesh& mesh, const VertexFaces& around, const std::unordered_map<std::uint64_t, int>& per_edge,
           std::int32_t v, std::vector<int>* fan) {
  const std::size_t begin = around.start[std::size_t(v)], n = around.start[std::size_t(v) + 1] - begin;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& fi = mesh.faces[std::size_t(around.faces[begin + i])];
      const auto& fj = mesh.faces[std::size_t(around.faces[begin + j])];
      for (const auto w : fi)
        if (w != v && std::find(fj.begin(), fj.end(), w) != fj.end() && per_edge.at(UndirectedKey(v, w)) == 2)
          parent[std::size_t(find(int(i)))] = find(int(j));
    }
  fan->assign(n, -1);
  std::unordered_map<int, int> number;
  for (std::size_t i = 0; i < n; ++i) (*fan)[i] = number.try_emplace(find(int(i)), int(number.size())).first->second;
  return int(number.size());
}

Eigen::Vector3f FaceNormal(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  return (b - a).cross(c - a);
}

// A triangle's height over its longest edge (0 for a needle or a sliver, 0.87 equilateral).
float Shape(const Eigen::Vector3f p[3]) {
  const float longest_sq = std::max({(p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm()});
  return longest_sq > 0 ? FaceNormal(p[0], p[1], p[2]).norm() / longest_sq : 0.0f;
}

// Edge collapses on a mesh kept as face lists per vertex (see DecimateManifold).
class Collapser {
 public:
  explicit Collapser(TriangleMesh* mesh) : mesh_(*mesh), faces_of_(mesh->vertices_mm.size()), stamp_(mesh->vertices_mm.size(), 0) {
    alive_.assign(mesh_.faces.size(), true);
    for (std::size_t i = 0; i < mesh_.faces.size(); ++i)
      for (const auto v : mesh_.faces[i]) faces_of_[std::size_t(v)].push_back(std::int32_t(i));
    faces_left_ = mesh_.faces.size();
    for (const auto& f : mesh_.faces)
      for (int k = 0; k < 3; ++k)
        if (f[k] < f[(k + 1) % 3]) Push(f[k], f[(k + 1) % 3]);
  }

  void Run(std::size_t target_faces) {
    while (faces_left_ > target_faces && !queue_.empty()) {
      const Candidate c = queue_.top();
      queue_.pop();
      if (c.stamp_a != stamp_[std::size_t(c.a)] || c.stamp_b != stamp_[std::size_t(c.b)]) continue;  // stale
      TryCollapse(c.a, c.b);
    }
    std::vector<std::array<std::int32_t, 3>> kept;
    for (std::size_t i = 0; i < mesh_.faces.size(); ++i)
      if (alive_[i]) kept.push_back(mesh_.faces[i]);
    mesh_.faces = std::move(kept);
  }

 private:
  struct Candidate {
    float length_sq;
    std::int32_t a, b;
    int stamp_a, stamp_b;
    bool operator<(const Candidate& o) const { return length_sq > o.length_sq; }  // shortest on top
  };

  void Push(std::int32_t a, std::int32_t b) {
    const float length_sq = (mesh_.vertices_mm[std::size_t(a)] - mesh_.vertices_mm[std::size_t(b)]).squaredNorm();
    queue_.push({length_sq, a, b, stamp_[std::size_t(a)], stamp_[std::size_t(b)]});
  }

  // How many live faces around v use each neighbour: 2 inside, 1 along the boundary.
  std::unordered_map<std::int32_t, int> NeighbourUses(std::int32_t v) const {
    std::unordered_map<std::int32_t, int> uses;
    for (const auto f : faces_of_[std::size_t(v)])
      for (const auto w : mesh_.faces[std::size_t(f)])
        if (w != v) ++uses[w];
    return uses;
  }

  static bool OnBoundary(const std::unordered_map<std::int32_t, int>& uses) {
    return std::any_of(uses.begin(), uses.end(), [](const auto& u) { return u.second == 1; });
  }

  // The link condition and the boundary rule (see the header).
  bool KeepsManifold(std::int32_t a, std::int32_t b, const std::vector<std::int32_t>& shared) const {
    const auto around_a = NeighbourUses(a), around_b = NeighbourUses(b);
    std::size_t common = 0;
    for (const auto& [w, uses] : around_a) common += w != b && around_b.count(w);
    if (common != shared.size()) return false;
    if (shared.size() == 2 && OnBoundary(around_a) && OnBoundary(around_b)) return false;
    // A closed tetrahedron (or a lone triangle) would collapse to nothing.
    return around_a.size() + around_b.size() > 6;
  }

  // No face around the collapse turns over or becomes a sliver when a and b move to `to`.
  bool KeepsShape(std::int32_t a, std::int32_t b, const Eigen::Vector3f& to) const {
    for (const std::int32_t v : {a, b})
      for (const auto f : faces_of_[std::size_t(v)]) {
        const auto& face = mesh_.faces[std::size_t(f)];
        if (std::find(face.begin(), face.end(), v == a ? b : a) != face.end()) continue;  // goes away
        Eigen::Vector3f p[3];
        for (int k = 0; k < 3; ++k) p[k] = mesh_.vertices_mm[std::size_t(face[k])];
        const Eigen::Vector3f before = FaceNormal(p[0], p[1], p[2]);
        const float shape_before = Shape(p);
        for (int k = 0; k < 3; ++k)
          if (face[k] == v) p[k] = to;
        const Eigen::Vector3f after = FaceNormal(p[0], p[1], p[2]);
        // A sliver (height under a twentieth of its longest edge) only where it was no worse.
        const float shape_after = Shape(p);
        if (shape_after < 0.05f && shape_after < shape_before) return false;
        if (after.dot(before) < 0.2f * after.norm() * before.norm()) return false;
      }
    return true;
  }

  void TryCollapse(std::int32_t a, std::int32_t b) {
    std::vector<std::int32_t> shared;
    for (const auto f : faces_of_[std::size_t(a)]) {
      const auto& face = mesh_.faces[std::size_t(f)];
      if (std::find(face.begin(), face.end(), b) != face.end()) shared.push_back(f);
    }
    if (shared.empty() || shared.size() > 2 || !KeepsManifold(a, b, shared)) return;
    const Eigen::Vector3f to = 0.5f * (mesh_.vertices_mm[std::size_t(a)] + mesh_.vertices_mm[std::size_t(b)]);
    if (!KeepsShape(a, b, to)) return;
    for (const auto f : shared) {
      alive_[std::size_t(f)] = false;
      for (const auto apex : mesh_.faces[std::size_t(f)])
        if (apex != a && apex != b) {
          auto& list = faces_of_[std::size_t(apex)];
          list.erase(std::remove(list.begin(), list.end(), f), list.end());
        }
    }
    faces_left_ -= shared.size();
    std::vector<std::int32_t> merged;
    for (const std::int32_t v : {a, b})
      for (const auto f : faces_of_[std::size_t(v)])
        if (alive_[std::size_t(f)]) {
          for (auto& w : mesh_.faces[std::size_t(f)])
            if (w == b) w = a;
          merged.push_back(f);
        }
    faces_of_[std::size_t(a)] = std::move(merged);
    faces_of_[std::size_t(b)].clear();
    mesh_.vertices_mm[std::size_t(a)] = to;
    if (!mesh_.colors.empty())
      for (int k = 0; k < 3; ++k)
        mesh_.colors[std::size_t(a)][k] = std::uint8_t((int(mesh_.colors[std::size_t(a)][k]) + mesh_.colors[std::size_t(b)][k] + 1) / 2);
    ++stamp_[std::size_t(a)];
    ++stamp_[std::size_t(b)];
    // The faces around a's neighbours changed, so their edges are tried again (their old
    // entries go stale with the new stamps); a's own edges are among them.
    const auto around = NeighbourUses(a);
    for (const auto& [w, uses] : around) ++stamp_[std::size_t(w)];
    for (const auto& [w, uses] : around)
      for (const auto& [x, uses_x] : NeighbourUses(w)) Push(w, x);
  }

  TriangleMesh& mesh_;
  std::vector<std::vector<std::int32_t>> faces_of_;
  std::vector<int> stamp_;
  std::vector<bool> alive_;
  std::size_t faces_left_ = 0;
  std::priority_queue<Candidate> queue_;
};

}  // namespace

MeshTopology CheckTopology(const TriangleMesh& mesh) {
  MeshTopology t;
  std::unordered_map<std::uint64_t, std::pair<int, int>> uses;  // faces, and of them those running low -> high
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      auto& u = uses[UndirectedKey(f[k], f[(k + 1) % 3])];
      ++u.first;
      u.second += f[k] < f[(k + 1) % 3];
    }
  for (const auto& [edge, u] : uses) {
    t.edges_over_two_faces += u.first > 2;
    t.boundary_edges += u.first == 1;
    t.misoriented_edges += u.first == 2 && u.second != 1;
  }
  const VertexFaces around(mesh);
  const auto per_edge = FacesPerEdge(mesh);
  std::vector<int> fan;
  for (std::size_t v = 0; v < mesh.vertices_mm.size(); ++v)
    t.non_manifold_vertices += FansAt(mesh, around, per_edge, std::int32_t(v), &fan) > 1;
  return t;
}

std::size_t SplitNonManifoldVertices(TriangleMesh* mesh) {
  const VertexFaces around(*mesh);
  const auto per_edge = FacesPerEdge(*mesh);
  const std::size_t original = mesh->vertices_mm.size();
  // All fans first: the split renames vertices that later fans would look up.
  struct Split {
    std::size_t v;
    int fans;
    std::vector<int> fan;
  };
  std::vector<Split> splits;
  std::vector<int> fan;
  for (std::size_t v = 0; v < original; ++v)
    if (const int fans = FansAt(*mesh, around, per_edge, std::int32_t(v), &fan); fans > 1) splits.push_back({v, fans, fan});
  for (const Split& split : splits) {
    const std::size_t v = split.v;
    const int fans = split.fans;
    const Eigen::Vector3f at = mesh->vertices_mm[v];
    std::vector<Eigen::Vector3f> centre(std::size_t(fans), Eigen::Vector3f::Zero());
    std::vector<int> count(std::size_t(fans), 0);
    std::vector<std::int32_t> copy(std::size_t(fans), std::int32_t(split.v));
    for (int k = 1; k < fans; ++k) {
      copy[std::size_t(k)] = std::int32_t(mesh->vertices_mm.size());
      mesh->vertices_mm.push_back(at);
      if (!mesh->colors.empty()) mesh->colors.push_back(mesh->colors[v]);
    }
    for (std::size_t i = 0; i < split.fan.size(); ++i) {
      auto& face = mesh->faces[std::size_t(around.faces[around.start[v] + i])];
      const std::size_t k = std::size_t(split.fan[i]);
      for (auto& w : face) {
        if (w == std::int32_t(v)) {
          w = copy[k];
        } else {
          centre[k] += mesh->vertices_mm[std::size_t(w)];
          ++count[k];
        }
      }
    }
    for (std::size_t k = 0; k < copy.size(); ++k)
      mesh->vertices_mm[std::size_t(copy[k])] = at + 0.05f * (centre[k] / float(count[k]) - at);
  }
  return mesh->vertices_mm.size() - original;
}

void DecimateManifold(TriangleMesh* mesh, std::size_t target_faces) {
  if (mesh->faces.size() <= target_faces) return;
  Collapser(mesh).Run(target_faces);
  DropUnusedVertices(mesh);
}

void DropUnusedVertices(TriangleMesh* mesh) {
  std::vector<std::int32_t> remap(mesh->vertices_mm.size(), -1);
  TriangleMesh out;
  for (auto& f : mesh->faces)
    for (auto& v : f) {
      if (remap[std::size_t(v)] < 0) {
        remap[std::size_t(v)] = std::int32_t(out.vertices_mm.size());
        out.vertices_mm.push_back(mesh->vertices_mm[std::size_t(v)]);
        if (!mesh->colors.empty()) out.colors.push_back(mesh->colors[std::size_t(v)]);
      }
      v = remap[std::size_t(v)];
    }
  out.faces = std::move(mesh->faces);
  *mesh = std::move(out);
}

}  // namespace colorscan::core
