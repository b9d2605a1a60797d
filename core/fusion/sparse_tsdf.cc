#include "core/fusion/sparse_tsdf.h"

#include <cmath>
#include <unordered_map>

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
  const int reach = int(std::ceil(truncation / v));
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
          if (across_sq > 2.25f * v * v) continue;  // the point's footprint: 1.5 voxels across its normal
          const float w = std::exp(-across_sq / (v * v));
          Voxel& voxel = volume[c];
          voxel.sdf_weighted += w * d;
          voxel.weight += w;
          if (cloud.has_colors()) voxel.r += w * cloud.colors[i][0], voxel.g += w * cloud.colors[i][1], voxel.b += w * cloud.colors[i][2];
        }
  }
  return volume;
}

const Cell kCorner[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
const int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

struct Extractor {
  const Volume& volume;
  const TsdfOptions& o;
  TriangleMesh mesh;
  std::unordered_map<Cell, std::int32_t, CellHash> vertex_of_cell;

  const Voxel* Seen(const Cell& c) const {
    const auto it = volume.find(c);
    return it != volume.end() && it->second.weight >= o.min_weight ? &it->second : nullptr;
  }

  // The cell with minimum corner c: its vertex at the mean of the crossings on its edges.
  std::int32_t CellVertex(const Cell& c) {
    if (const auto it = vertex_of_cell.find(c); it != vertex_of_cell.end()) return it->second;
    const Voxel* corner[8];
    for (int k = 0; k < 8; ++k)
      if (!(corner[k] = Seen(c + kCorner[k]))) return vertex_of_cell[c] = -1;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero(), color = Eigen::Vector3f::Zero();
    int crossings = 0;
    float color_weight = 0;
    for (const auto& e : kEdge) {
      const float a = corner[e[0]]->Sdf(), b = corner[e[1]]->Sdf();
      if ((a < 0) == (b < 0)) continue;
      const float t = a / (a - b);
      sum += (c + kCorner[e[0]]).cast<float>() * (1 - t) + (c + kCorner[e[1]]).cast<float>() * t;
      ++crossings;
    }
    if (crossings == 0) return vertex_of_cell[c] = -1;
    for (int k = 0; k < 8; ++k) {
      const Voxel& x = *corner[k];
      color += Eigen::Vector3f(x.r, x.g, x.b);
      color_weight += x.weight;
    }
    const Eigen::Vector3f position = (sum / float(crossings) + Eigen::Vector3f::Constant(0.5f)) * o.voxel_mm;
    mesh.vertices_mm.push_back(position);
    color /= std::max(color_weight, 1e-6f);
    mesh.colors.push_back({std::uint8_t(std::clamp(color.x(), 0.0f, 255.0f)), std::uint8_t(std::clamp(color.y(), 0.0f, 255.0f)),
                           std::uint8_t(std::clamp(color.z(), 0.0f, 255.0f))});
    return vertex_of_cell[c] = std::int32_t(mesh.vertices_mm.size() - 1);
  }

  // The voxel edge from c along `axis` crosses the surface: join the four cells around it.
  void EdgeQuad(const Cell& c, int axis, bool inside_first) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    Cell around[4] = {c, c, c, c};
    around[1][u] -= 1;
    around[2][u] -= 1, around[2][w] -= 1;
    around[3][w] -= 1;
    std::int32_t v[4];
    for (int k = 0; k < 4; ++k)
      if ((v[k] = CellVertex(around[k])) < 0) return;
    // Counter-clockwise seen from outside (where the distance is positive).
    if (inside_first) {
      mesh.faces.push_back({v[0], v[1], v[2]});
      mesh.faces.push_back({v[0], v[2], v[3]});
    } else {
      mesh.faces.push_back({v[0], v[2], v[1]});
      mesh.faces.push_back({v[0], v[3], v[2]});
    }
  }
};

}  // namespace

std::string TsdfOptions::Validate() const {
  if (!(voxel_mm > 0.05f && voxel_mm < 20)) return "voxel_mm must be in (0.05, 20) mm";
  if (!(truncation_voxels >= 1.5f && truncation_voxels <= 10)) return "truncation_voxels must be in [1.5, 10]";
  if (!(min_weight > 0)) return "min_weight must be positive";
  return {};
}

TriangleMesh IntegrateAndExtract(const PointCloud& cloud, const TsdfOptions& o) {
  if (const std::string bad = o.Validate(); !bad.empty()) throw InputError("mesh options: " + bad);
  if (!cloud.empty() && !cloud.has_normals()) throw InputError("mesh: the cloud has no normals");
  const Volume volume = Integrate(cloud, o);
  Extractor ex{volume, o, {}, {}};
  for (const auto& [c, voxel] : volume) {
    if (voxel.weight < o.min_weight) continue;
    const bool inside = voxel.Sdf() < 0;
    for (int axis = 0; axis < 3; ++axis) {
      Cell next = c;
      next[axis] += 1;
      const Voxel* n = ex.Seen(next);
      if (n && (n->Sdf() < 0) != inside) ex.EdgeQuad(c, axis, inside);
    }
  }
  if (!cloud.has_colors()) ex.mesh.colors.clear();
  return std::move(ex.mesh);
}

}  // namespace colorscan::core
