#include "core/fusion/sparse_tsdf.h"

#include <cmath>
#include <unordered_map>

#include <Eigen/Geometry>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

using Cell = Eigen::Vector3i;

struct CellHash {
  std::size_t operator()(const Cell& c) const {
    return std::size_t(c.x()) * 73856093u ^ std::size_t(c.y()) * 19349663u ^ std::size_t(c.z()) * 83492791u;
  }
};

struct Voxel {
  float sdf_weighted = 0, weight = 0;
  float r = 0, g = 0, b = 0;
  float Sdf() const { return sdf_weighted / weight; }
};

using Volume = std::unordered_map<Cell, Voxel, CellHash>;

Volume Integrate(const PointCloud& cloud, const TsdfOptions& o) {
  Volume volume;
  volume.reserve(cloud.size() * 8);
  const float v = o.voxel_mm, truncation = o.truncation_voxels * v;
  // The footprint bridges the gaps between a sparse scan's laser lines (every third step: about
  // 0.6 mm), which a narrower one leaves as holes; its Gaussian keeps the same shape at any size.
  const float footprint_sq = o.footprint_voxels * o.footprint_voxels * v * v;
  const float sigma_sq = footprint_sq / 2.25f;
  const int reach = int(std::ceil(std::max(truncation, o.footprint_voxels * v) / v));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = cloud.positions_mm[i], n = cloud.normals[i];
    const Cell centre(int(std::floor(p.x() / v)), int(std::floor(p.y() / v)), int(std::floor(p.z() / v)));
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz) {
          const Cell c = centre + Cell(dx, dy, dz);
          const Eigen::Vector3f x = (c.cast<float>() + Eigen::Vector3f::Constant(0.5f)) * v;
          const float d = n.dot(x - p);
          if (std::abs(d) > truncation) continue;
          const float across_sq = (x - p - n * d).squaredNorm();
          if (across_sq > footprint_sq) continue;
          const float w = std::exp(-across_sq / sigma_sq);
          Voxel& voxel = volume[c];
          voxel.sdf_weighted += w * d;
          voxel.weight += w;
          if (cloud.has_colors()) voxel.r += w * cloud.colors[i][0], voxel.g += w * cloud.colors[i][1], voxel.b += w * cloud.colors[i][2];
        }
  }
  return volume;
}

// Each voxel cell (the cube between eight voxel centres) is split into the six tetrahedra of
// the Kuhn triangulation, all around its diagonal from corner 0 to corner 7: every cube face is
// cut along the same diagonal in both cells that share it, so the tetrahedra of all cells form
// one triangulation of the grid. Marching tetrahedra on it gives one surface segment per
// tetrahedron face, shared by the two tetrahedra of that face: every edge of the mesh has at
// most two triangles (Surface Nets could join two sheets in one cell and give an edge four).
// Corner k of a cell is c + (k & 1, k >> 1 & 1, k >> 2 & 1).
const int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

Cell CornerOf(const Cell& c, int k) { return c + Cell(k & 1, (k >> 1) & 1, (k >> 2) & 1); }

std::uint64_t GridKey(const Cell& c) {
  auto part = [](int v) { return std::uint64_t(std::int64_t(v) + (1 << 20)) & 0x1FFFFF; };
  return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
}

struct Extractor {
  const Volume& volume;
  const TsdfOptions& o;
  TriangleMesh mesh;
  std::unordered_map<std::uint64_t, std::int32_t> vertex_of_edge[7];  // per grid edge direction (1..7)

  const Voxel* Seen(const Cell& c) const {
    const auto it = volume.find(c);
    return it != volume.end() && it->second.weight >= o.min_weight ? &it->second : nullptr;
  }

  // The vertex where the iso-surface crosses the grid edge between corners a and b (one of
  // the tetrahedra's edges: a cube edge, a face diagonal or the cube diagonal), shared by every
  // tetrahedron with that edge.
  std::int32_t EdgeVertex(const Cell& a, const Voxel& va, const Cell& b, const Voxel& vb) {
    // Every edge of the Kuhn tetrahedra steps by 0 or +1 along each axis from its low corner:
    // the low corner and the step's direction name the edge.
    const bool ordered = (b - a).minCoeff() >= 0;
    const Cell& low = ordered ? a : b;
    const Cell d = ordered ? Cell(b - a) : Cell(a - b);
    const int direction = (d.x() != 0) | ((d.y() != 0) << 1) | ((d.z() != 0) << 2);
    auto [it, added] = vertex_of_edge[direction - 1].try_emplace(GridKey(low), std::int32_t(mesh.vertices_mm.size()));
    if (!added) return it->second;
    const float sa = va.Sdf(), sb = vb.Sdf();
    // Kept off the corners by 2 % of a voxel (0.008 mm), so that two edges that meet there
    // never give one point twice and the triangles around a corner where the distance is about
    // zero are not so small that a self-intersection test in float precision sees them cross.
    const float t = std::clamp(sa / (sa - sb), 0.02f, 0.98f);
    const Eigen::Vector3f at = a.cast<float>() * (1 - t) + b.cast<float>() * t;
    mesh.vertices_mm.push_back((at + Eigen::Vector3f::Constant(0.5f)) * o.voxel_mm);
    const Eigen::Vector3f ca = Eigen::Vector3f(va.r, va.g, va.b) / std::max(va.weight, 1e-6f);
    const Eigen::Vector3f cb = Eigen::Vector3f(vb.r, vb.g, vb.b) / std::max(vb.weight, 1e-6f);
    const Eigen::Vector3f color = (ca * (1 - t) + cb * t).cwiseMax(0.0f).cwiseMin(255.0f);
    mesh.colors.push_back({std::uint8_t(std::lround(color.x())), std::uint8_t(std::lround(color.y())),
                           std::uint8_t(std::lround(color.z()))});
    return it->second;
  }

  // A triangle turned so that its normal points from the inside corners to the outside ones
  // (counter-clockwise seen from outside, where the distance is positive).
  void AddTriangle(std::int32_t a, std::int32_t b, std::int32_t c, const Eigen::Vector3f& outward) {
    const Eigen::Vector3f n = (mesh.vertices_mm[b] - mesh.vertices_mm[a]).cross(mesh.vertices_mm[c] - mesh.vertices_mm[a]);
    if (n.dot(outward) >= 0)
      mesh.faces.push_back({a, b, c});
    else
      mesh.faces.push_back({a, c, b});
  }

  void Tetrahedron(const Cell corner[4], const Voxel* value[4]) {
    int inside[4], outside[4], ni = 0, no = 0;
    Eigen::Vector3f inside_mean = Eigen::Vector3f::Zero(), outside_mean = Eigen::Vector3f::Zero();
    for (int k = 0; k < 4; ++k) {
      if (value[k]->Sdf() < 0)
        inside[ni++] = k, inside_mean += corner[k].cast<float>();
      else
        outside[no++] = k, outside_mean += corner[k].cast<float>();
    }
    if (ni == 0 || no == 0) return;
    const Eigen::Vector3f outward = outside_mean / float(no) - inside_mean / float(ni);
    auto vertex = [&](int a, int b) { return EdgeVertex(corner[a], *value[a], corner[b], *value[b]); };
    if (ni == 1 || no == 1) {  // one corner apart from the other three: one triangle
      const int lone = ni == 1 ? inside[0] : outside[0];
      const int* others = ni == 1 ? outside : inside;
      AddTriangle(vertex(lone, others[0]), vertex(lone, others[1]), vertex(lone, others[2]), outward);
      return;
    }
    // Two and two: the quad around the tetrahedron's middle, as two triangles.
    const std::int32_t v00 = vertex(inside[0], outside[0]), v01 = vertex(inside[0], outside[1]),
                       v11 = vertex(inside[1], outside[1]), v10 = vertex(inside[1], outside[0]);
    AddTriangle(v00, v01, v11, outward);
    AddTriangle(v00, v11, v10, outward);
  }

  void ExtractCell(const Cell& c) {
    const Voxel* value[8];
    for (int k = 0; k < 8; ++k) value[k] = Seen(CornerOf(c, k));
    for (const auto& tet : kTetrahedra) {
      Cell corner[4];
      const Voxel* v[4];
      bool seen = true;
      for (int k = 0; k < 4; ++k) seen = seen && (v[k] = value[tet[k]]) != nullptr, corner[k] = CornerOf(c, tet[k]);
      if (seen) Tetrahedron(corner, v);
    }
  }
};

}  // namespace

std::string TsdfOptions::Validate() const {
  if (!(voxel_mm > 0.05f && voxel_mm < 20)) return "voxel_mm must be in (0.05, 20) mm";
  if (!(truncation_voxels >= 1.5f && truncation_voxels <= 10)) return "truncation_voxels must be in [1.5, 10]";
  if (!(min_weight > 0)) return "min_weight must be positive";
  if (!(footprint_voxels >= 1 && footprint_voxels <= 5)) return "footprint_voxels must be in [1, 5]";
  return {};
}

TriangleMesh IntegrateAndExtract(const PointCloud& cloud, const TsdfOptions& o) {
  if (const std::string bad = o.Validate(); !bad.empty()) throw InputError("mesh options: " + bad);
  if (!cloud.empty() && !cloud.has_normals()) throw InputError("mesh: the cloud has no normals");
  const Volume volume = Integrate(cloud, o);
  Extractor ex{volume, o, {}, {}};
  // Every seen voxel is the low corner of one cell; cells without eight seen corners give
  // only the tetrahedra whose four corners are seen.
  for (const auto& [c, voxel] : volume)
    if (voxel.weight >= o.min_weight) ex.ExtractCell(c);
  if (!cloud.has_colors()) ex.mesh.colors.clear();
  return std::move(ex.mesh);
}

}  // namespace colorscan::core
