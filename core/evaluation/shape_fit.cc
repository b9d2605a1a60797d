#include "core/evaluation/shape_fit.h"

#include <random>

#include <Eigen/Dense>

#include "core/geometry/evenly_spaced.h"

namespace colorscan::core {
namespace {

// The sphere through four points: |p|^2 = 2 c.p + k with k = r^2 - |c|^2, linear in (c, k).
std::optional<Sphere> SphereThrough(const Eigen::Vector3d* p[4]) {
  Eigen::Matrix4d a;
  Eigen::Vector4d b;
  for (int i = 0; i < 4; ++i) {
    a.row(i) << 2 * p[i]->transpose(), 1.0;
    b(i) = p[i]->squaredNorm();
  }
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(a);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Vector4d x = lu.solve(b);
  const double r2 = x(3) + x.head<3>().squaredNorm();
  if (!(r2 > 0)) return std::nullopt;
  return Sphere{x.head<3>(), std::sqrt(r2)};
}

template <typename Distance>
std::size_t CountWithin(const std::vector<Eigen::Vector3d>& points, double limit, Distance distance) {
  std::size_t count = 0;
  for (const auto& p : points) count += std::abs(distance(p)) <= limit;
  return count;
}

}  // namespace

Sphere FitSphereLeastSquares(const std::vector<Eigen::Vector3d>& points, const Sphere& start) {
  Sphere s = start;
  for (int iteration = 0; iteration < 30; ++iteration) {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    for (const auto& p : points) {
      const Eigen::Vector3d offset = p - s.center_mm;
      const double length = offset.norm();
      if (length < 1e-12) continue;
      Eigen::Vector4d j;
      j << -offset / length, -1.0;  // d(|p - c| - r) / d(c, r)
      jtj += j * j.transpose();
      jtr += j * (length - s.radius_mm);
    }
    const Eigen::Vector4d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    s.center_mm += step.head<3>();
    s.radius_mm += step(3);
    if (step.norm() < 1e-9) break;
  }
  return s;
}

std::optional<Sphere> FindSphereRansac(const std::vector<Eigen::Vector3d>& all_points, double min_radius_mm,
                                       double max_radius_mm, const RansacOptions& options) {
  const std::vector<Eigen::Vector3d> points = EvenlySpaced(all_points, options.max_points);
  if (points.size() < 4) return std::nullopt;
  std::mt19937 random(options.seed);
  std::uniform_int_distribution<std::size_t> any(0, points.size() - 1);
  const double near_mm2 = 4 * max_radius_mm * max_radius_mm;
  std::optional<Sphere> best;
  std::size_t best_support = 3;
  std::vector<std::size_t> near;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const Eigen::Vector3d& seed = points[any(random)];
    near.clear();
    for (std::size_t i = 0; i < points.size(); ++i)
      if ((points[i] - seed).squaredNorm() < near_mm2) near.push_back(i);
    if (near.size() < 4) continue;
    std::uniform_int_distribution<std::size_t> pick(0, near.size() - 1);
    const Eigen::Vector3d* sample[4] = {&seed, &points[near[pick(random)]], &points[near[pick(random)]],
                                        &points[near[pick(random)]]};
    const std::optional<Sphere> s = SphereThrough(sample);
    if (!s || s->radius_mm < min_radius_mm || s->radius_mm > max_radius_mm) continue;
    const std::size_t support =
        CountWithin(points, options.inlier_mm, [&](const Eigen::Vector3d& p) { return s->SignedDistance(p); });
    if (support > best_support) best = s, best_support = support;
  }
  return best;
}

std::optional<Eigen::Vector4d> FindPlaneRansac(const std::vector<Eigen::Vector3d>& all_points,
                                               const RansacOptions& options) {
  const std::vector<Eigen::Vector3d> points = EvenlySpaced(all_points, options.max_points);
  if (points.size() < 3) return std::nullopt;
  std::mt19937 random(options.seed);
  std::uniform_int_distribution<std::size_t> any(0, points.size() - 1);
  std::optional<Eigen::Vector4d> best;
  std::size_t best_support = 2;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const Eigen::Vector3d &a = points[any(random)], &b = points[any(random)], &c = points[any(random)];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-6) continue;
    Eigen::Vector4d plane;
    plane << normal.normalized(), -normal.normalized().dot(a);
    const std::size_t support = CountWithin(points, options.inlier_mm, [&](const Eigen::Vector3d& p) {
      return plane.head<3>().dot(p) + plane(3);
    });
    if (support > best_support) best = plane, best_support = support;
  }
  return best;
}

}  // namespace colorscan::core
