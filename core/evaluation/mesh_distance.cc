#include "core/evaluation/mesh_distance.h"

#include <algorithm>
#include <cmath>

#include <nanoflann.hpp>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// Closest point on triangle (a, b, c) to p, with its barycentric weights (Ericson,
// "Real-Time Collision Detection", 5.1.5).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, Eigen::Vector3d* weights) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { *weights = {1, 0, 0}; return a; }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { *weights = {0, 1, 0}; return b; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    *weights = {1 - v, v, 0};
    return a + v * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { *weights = {0, 0, 1}; return c; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    *weights = {1 - w, 0, w};
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    *weights = {0, 1 - w, w};
    return b + w * (c - b);
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  *weights = {1 - v - w, v, w};
  return a + ab * v + ac * w;
}

struct CentroidCloud {
  std::vector<Eigen::Vector3f> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using CentroidTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CentroidCloud>,
                                                         CentroidCloud, 3>;

}  // namespace

struct MeshDistance::Impl {
  const TriangleMesh& mesh;
  CentroidCloud centroids;
  float max_centroid_radius = 0;  // farthest vertex from its triangle's centroid
  std::unique_ptr<CentroidTree> tree;

  explicit Impl(const TriangleMesh& m) : mesh(m) {}
};

MeshDistance::MeshDistance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {
  if (mesh.faces.empty()) throw InputError("distance to a mesh: the mesh has no faces");
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f c = (mesh.vertices_mm[f[0]] + mesh.vertices_mm[f[1]] + mesh.vertices_mm[f[2]]) / 3;
    impl_->centroids.points.push_back(c);
    for (int k = 0; k < 3; ++k)
      impl_->max_centroid_radius = std::max(impl_->max_centroid_radius, (mesh.vertices_mm[f[k]] - c).norm());
  }
  impl_->tree = std::make_unique<CentroidTree>(3, impl_->centroids, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  impl_->tree->buildIndex();
}

MeshDistance::~MeshDistance() = default;

ClosestPoint MeshDistance::Closest(const Eigen::Vector3f& query) const {
  const TriangleMesh& mesh = impl_->mesh;
  const Eigen::Vector3d q = query.cast<double>();
  ClosestPoint best;
  double best_distance = 1e300;
  auto consider = [&](std::size_t face) {
    const auto& f = mesh.faces[face];
    Eigen::Vector3d w;
    const Eigen::Vector3d p = ClosestOnTriangle(q, mesh.vertices_mm[f[0]].cast<double>(),
                                                mesh.vertices_mm[f[1]].cast<double>(),
                                                mesh.vertices_mm[f[2]].cast<double>(), &w);
    const double d = (p - q).norm();
    if (d >= best_distance) return;
    best_distance = d;
    best.point_mm = p.cast<float>();
    if (!mesh.colors.empty()) {
      Eigen::Vector3d color = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k)
        color += w[k] * Eigen::Vector3d(mesh.colors[f[k]][0], mesh.colors[f[k]][1], mesh.colors[f[k]][2]);
      best.color_srgb = color.cast<float>();
    }
  };
  // The nearest centroid bounds the answer; every triangle that could beat it has its centroid
  // within that bound plus the largest centroid-to-vertex distance.
  unsigned nearest = 0;
  float nearest_sq = 0;
  impl_->tree->knnSearch(query.data(), 1, &nearest, &nearest_sq);
  consider(nearest);
  const float radius = float(best_distance) + impl_->max_centroid_radius;
  std::vector<std::pair<unsigned, float>> candidates;
  impl_->tree->radiusSearch(query.data(), radius * radius, candidates, nanoflann::SearchParams(32, 0, false));
  for (const auto& c : candidates) consider(c.first);
  best.distance_mm = float(best_distance);
  return best;
}

TriangleMesh MergeMeshes(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out = a;
  const auto offset = static_cast<std::int32_t>(a.vertices_mm.size());
  out.vertices_mm.insert(out.vertices_mm.end(), b.vertices_mm.begin(), b.vertices_mm.end());
  if (!a.colors.empty() || !b.colors.empty()) {
    out.colors.resize(a.vertices_mm.size(), Rgb8{128, 128, 128});
    if (b.colors.empty()) out.colors.resize(out.vertices_mm.size(), Rgb8{128, 128, 128});
    else out.colors.insert(out.colors.end(), b.colors.begin(), b.colors.end());
  }
  for (const auto& f : b.faces) out.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  return out;
}

SurfaceAccuracy MeasureSurfaceAccuracy(const PointCloud& cloud, const TriangleMesh& truth) {
  SurfaceAccuracy result;
  result.points = cloud.size();
  if (cloud.empty()) return result;
  const MeshDistance distance(truth);
  std::vector<double> distances(cloud.size());
  std::vector<double> color_sq(cloud.size(), 0.0);
  const bool colors = cloud.has_colors() && !truth.colors.empty();
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const ClosestPoint c = distance.Closest(cloud.positions_mm[i]);
    distances[i] = c.distance_mm;
    if (colors)
      for (int k = 0; k < 3; ++k) {
        const double e = double(cloud.colors[i][k]) - c.color_srgb[k];
        color_sq[i] += e * e;
      }
  }
  double sum_sq = 0, color_sum = 0;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    sum_sq += distances[i] * distances[i];
    color_sum += color_sq[i];
  }
  result.surface_rms_mm = std::sqrt(sum_sq / distances.size());
  result.color_rmse = colors ? std::sqrt(color_sum / (3.0 * distances.size())) : 0.0;
  std::nth_element(distances.begin(), distances.begin() + distances.size() * 95 / 100, distances.end());
  result.surface_p95_mm = distances[distances.size() * 95 / 100];
  return result;
}

}  // namespace colorscan::core
