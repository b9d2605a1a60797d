#include "core/registration/icp.h"

#include <cmath>
#include <memory>

#include <Eigen/Cholesky>

#include "core/registration/cloud_geometry.h"
#include "core/registration/point_tree.h"

namespace colorscan::core {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

using Target = IcpTarget;

void LuminanceGradients(Target* t) {
  const std::size_t n = t->cloud.size();
  t->luma.resize(n);
  t->gradient.assign(n, Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < n; ++i) t->luma[i] = Luminance(t->cloud.colors[i]);
#pragma omp parallel for schedule(dynamic, 512)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    std::vector<std::int32_t> near;
    t->tree.Knn(t->cloud.positions_mm[i], 10, &near, nullptr);
    const Eigen::Vector3d q = t->cloud.positions_mm[i].cast<double>(), nq = t->cloud.normals[i].cast<double>();
    Eigen::Matrix3d a = 10.0 * nq * nq.transpose();  // the n . d = 0 constraint, weighted
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const auto j : near) {
      if (std::size_t(j) == std::size_t(i)) continue;
      Eigen::Vector3d d = t->cloud.positions_mm[j].cast<double>() - q;
      d -= nq * nq.dot(d);
      a += d * d.transpose();
      b += d * double(t->luma[j] - t->luma[i]);
    }
    const Eigen::Vector3d g = a.ldlt().solve(b);
    if (g.allFinite()) t->gradient[i] = g.cast<float>();
  }
}

// A point is on the edge when the centroid of its neighbours sits off it by more than a
// quarter of the neighbourhood's radius, across the surface.
void BoundaryFlags(Target* t) {
  const std::size_t n = t->cloud.size();
  t->boundary.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 512)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    std::vector<std::int32_t> near;
    std::vector<float> d2;
    t->tree.Knn(t->cloud.positions_mm[i], 16, &near, &d2);
    if (near.size() < 6) { t->boundary[i] = 1; continue; }
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const auto j : near) mean += t->cloud.positions_mm[j];
    mean /= float(near.size());
    Eigen::Vector3f offset = mean - t->cloud.positions_mm[i];
    if (t->cloud.has_normals()) offset -= t->cloud.normals[i] * t->cloud.normals[i].dot(offset);
    t->boundary[i] = offset.norm() > 0.25f * std::sqrt(d2.back());
  }
}

std::vector<std::int32_t> EvenSubsample(std::size_t size, int max_points) {
  std::vector<std::int32_t> picked;
  const std::size_t count = max_points > 0 ? std::min(size, std::size_t(max_points)) : size;
  const double step = double(size) / double(std::max<std::size_t>(count, 1));
  for (std::size_t k = 0; k < count; ++k) picked.push_back(std::int32_t(std::size_t(double(k) * step)));
  return picked;
}

struct Pair {
  Eigen::Vector3d p;  // source point, moved
  std::int32_t q;
  float source_luma;
};

struct LevelOutcome {
  std::vector<Pair> pairs;
  double rms_mm = 0, color_rms = 0;
};

std::vector<Pair> FindPairs(const Target& s, const std::vector<std::int32_t>& sample, const Target& t,
                            const Eigen::Isometry3d& transform, float max_distance_mm, float min_normal_cos,
                            bool drop_boundary) {
  const PointCloud& source = s.cloud;
  const bool colored = source.has_colors() && !t.luma.empty();
  std::vector<Pair> pairs(sample.size());
  std::vector<char> ok(sample.size(), 0);
  const Eigen::Isometry3f tf = transform.cast<float>();
  const Eigen::Matrix3f r = tf.linear();
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < std::int64_t(sample.size()); ++k) {
    const std::int32_t i = sample[k];
    if (drop_boundary && !s.boundary.empty() && s.boundary[i]) continue;
    const Eigen::Vector3f p = tf * source.positions_mm[i];
    float d2 = 0;
    const std::int32_t q = t.tree.Nearest(p, &d2);
    if (q < 0 || d2 > max_distance_mm * max_distance_mm) continue;
    if (drop_boundary && !t.boundary.empty() && t.boundary[q]) continue;
    if (std::abs((r * source.normals[i]).dot(t.cloud.normals[q])) < min_normal_cos) continue;
    pairs[k] = {p.cast<double>(), q, colored ? Luminance(source.colors[i]) : 0.0f};
    ok[k] = 1;
  }
  std::vector<Pair> kept;
  kept.reserve(sample.size());
  for (std::size_t k = 0; k < sample.size(); ++k)
    if (ok[k]) kept.push_back(pairs[k]);
  return kept;
}

// One Gauss-Newton step of the joint objective; returns the left increment [w, t].
// The pair's geometric residual (mm) and its gradient in p: to the target's quadric when asked
// and fitted, else to its tangent plane.
double GeometricResidual(const Pair& pr, const Target& t, bool quadric, Eigen::Vector3d* gradient) {
  const Eigen::Vector3d q = t.cloud.positions_mm[pr.q].cast<double>(), n = t.cloud.normals[pr.q].cast<double>();
  if (quadric && !t.quadrics.empty()) return QuadricResidual(t.quadrics[pr.q], q, n, pr.p, gradient);
  *gradient = n;
  return n.dot(pr.p - q);
}

Vector6d SolveStep(const std::vector<Pair>& pairs, const Target& t, double lambda, double gain, double scale_mm,
                   bool quadric, Matrix6d* geometric_information) {
  Matrix6d a = Matrix6d::Zero();
  Vector6d b = Vector6d::Zero();
  geometric_information->setZero();
  const double wg = std::sqrt(1 - lambda), wc = std::sqrt(lambda);
  for (const Pair& pr : pairs) {
    const Eigen::Vector3d q = t.cloud.positions_mm[pr.q].cast<double>(), n = t.cloud.normals[pr.q].cast<double>();
    Eigen::Vector3d gradient;
    const double rg = GeometricResidual(pr, t, quadric, &gradient);
    const double robust = 1.0 / (1.0 + (rg / scale_mm) * (rg / scale_mm));  // Cauchy weight
    Vector6d jg;
    jg << pr.p.cross(gradient), gradient;
    a += robust * wg * wg * jg * jg.transpose();
    b += robust * wg * wg * jg * rg;
    *geometric_information += jg * jg.transpose();
    if (lambda > 0) {
      const Eigen::Vector3d d = t.gradient[pr.q].cast<double>();
      const Eigen::Vector3d on_plane = pr.p - n * rg;
      const double rc = (t.luma[pr.q] + d.dot(on_plane - q)) - gain * pr.source_luma;
      Vector6d jc;
      jc << pr.p.cross(d), d;
      a += robust * wc * wc * jc * jc.transpose();
      b += robust * wc * wc * jc * rc;
    }
  }
  a.diagonal().array() += 1e-9;
  return -a.ldlt().solve(b);
}

Eigen::Isometry3d Increment(const Vector6d& x) {
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  const double angle = x.head<3>().norm();
  if (angle > 0) step.linear() = Eigen::AngleAxisd(angle, x.head<3>() / angle).toRotationMatrix();
  step.translation() = x.tail<3>();
  return step;
}

double Gain(const std::vector<Pair>& pairs, const Target& t) {
  double s = 0, q = 0;
  for (const Pair& p : pairs) s += p.source_luma, q += t.luma[p.q];
  return s > 1e-6 ? q / s : 1.0;
}

}  // namespace

IcpTarget::IcpTarget(PointCloud c) : cloud(std::move(c)), tree(cloud.positions_mm) {
  BoundaryFlags(this);
  if (cloud.has_normals()) quadrics = FitLocalQuadrics(cloud, tree);
  if (cloud.has_colors() && cloud.has_normals()) LuminanceGradients(this);
}

IcpResult RefineIcp(const PointCloud& source_full, const PointCloud& target_full,
                    const Eigen::Isometry3d& initial, const IcpOptions& o) {
  std::vector<std::unique_ptr<IcpTarget>> sources, targets;
  std::vector<const IcpTarget*> source_levels, target_levels;
  for (const IcpLevel& level : o.levels) {
    sources.push_back(std::make_unique<IcpTarget>(level.voxel_mm > 0 ? VoxelDownsample(source_full, level.voxel_mm) : source_full));
    targets.push_back(std::make_unique<IcpTarget>(level.voxel_mm > 0 ? VoxelDownsample(target_full, level.voxel_mm) : target_full));
    source_levels.push_back(sources.back().get());
    target_levels.push_back(targets.back().get());
  }
  return RefineIcpPrepared(source_levels, target_levels, initial, o);
}

IcpResult RefineIcpPrepared(const std::vector<const IcpTarget*>& source_levels,
                            const std::vector<const IcpTarget*>& target_levels, const Eigen::Isometry3d& initial,
                            const IcpOptions& o) {
  IcpResult result;
  result.target_from_source = initial;
  const float min_cos = float(std::cos(o.max_normal_angle_deg * M_PI / 180));
  const std::size_t levels = std::min({o.levels.size(), source_levels.size(), target_levels.size()});
  for (std::size_t l = 0; l < levels; ++l) {
    const IcpLevel& level = o.levels[l];
    const Target& source = *source_levels[l];
    const std::vector<std::int32_t> sample = EvenSubsample(source.cloud.size(), o.max_source_points);
    const Target& target = *target_levels[l];
    if (sample.empty() || target.cloud.empty()) break;
    const bool colored = source.cloud.has_colors() && !target.luma.empty();
    const bool use_color = o.color_weight > 0 && colored && level.photometric;
    const double lambda = use_color ? o.color_weight : 0.0;
    // The quadric only on the finest level: a coarse level's pairs lie farther from their
    // target point than its quadric's neighbourhood reaches.
    const bool quadric = o.point_to_quadric && l + 1 == levels;
    std::vector<Pair> pairs;
    for (int it = 0; it < level.max_iterations; ++it) {
      pairs = FindPairs(source, sample, target, result.target_from_source, level.max_distance_mm, min_cos,
                        o.drop_boundary_pairs);
      if (pairs.size() < 6) break;
      if (use_color) result.gain = Gain(pairs, target);
      const double scale_mm = level.robust_scale_mm > 0 ? level.robust_scale_mm : level.max_distance_mm / 3.0;
      const Vector6d x = SolveStep(pairs, target, lambda, result.gain, scale_mm, quadric, &result.information);
      if (!x.allFinite()) break;
      result.target_from_source = Increment(x) * result.target_from_source;
      if (x.head<3>().norm() < level.stop_rotation_rad && x.tail<3>().norm() < level.stop_translation_mm) break;
    }
    // The figures of the level (the last level's are the result's).
    pairs = FindPairs(source, sample, target, result.target_from_source, level.max_distance_mm, min_cos,
                      o.drop_boundary_pairs);
    if (colored && !use_color) result.gain = Gain(pairs, target);
    double sum_sq = 0, color_sq = 0;
    for (const Pair& pr : pairs) {
      Eigen::Vector3d gradient;
      const double rg = GeometricResidual(pr, target, quadric, &gradient);
      sum_sq += rg * rg;
      if (colored) color_sq += std::pow(target.luma[pr.q] - result.gain * pr.source_luma, 2);
    }
    result.pairs = pairs.size();
    result.fitness = double(pairs.size()) / double(sample.size());
    result.rms_mm = pairs.empty() ? 0 : std::sqrt(sum_sq / double(pairs.size()));
    result.color_rms = pairs.empty() ? 0 : std::sqrt(color_sq / double(pairs.size()));
    if (result.fitness < o.abandon_below_fitness) break;
  }
  return result;
}

}  // namespace colorscan::core
