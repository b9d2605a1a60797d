#include "core/fusion/surface_projection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// A floor for the residuals' robust sigma: on noise-free samples the residuals are rounding,
// and Tukey's weights must not then refuse points for being a micrometre off.
constexpr double kMinSigmaMm = 2e-4;

// The local frame of a neighbourhood: origin at its weighted centroid, n along its least spread.
struct LocalFrame {
  Eigen::Vector3d origin, e1, e2, n;
};

LocalFrame PrincipalFrame(const std::vector<Eigen::Vector3d>& offsets, const std::vector<double>& weights,
                          const Eigen::Vector3d& query) {
  double total = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < offsets.size(); ++i) mean += weights[i] * offsets[i], total += weights[i];
  mean /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const Eigen::Vector3d d = offsets[i] - mean;
    covariance += weights[i] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(covariance);  // eigenvalues ascending: column 0 is the normal
  LocalFrame f;
  f.origin = query + mean;
  f.n = eigen.eigenvectors().col(0).normalized();
  f.e1 = eigen.eigenvectors().col(2).normalized();
  f.e2 = f.n.cross(f.e1);
  return f;
}

// The height field h(u, v) = c0 + c1 u + c2 v over the frame's tangent plane (u, v in units of
// the radius, so the normal equations stay well conditioned). A plane, not a quadric: on the
// demo project a quadric's three extra coefficients added more noise (0.038 against 0.029 mm
// at 0.8 mm) than a plane's bias on the curved parts takes away (about kappa r^2 / 8).
using Monomials = Eigen::Vector3d;
Monomials MonomialsAt(double u, double v) { return {1, u, v}; }

struct HeightFit {
  Monomials c = Monomials::Zero();
  bool ok = false;
};

HeightFit FitHeights(const std::vector<Eigen::Vector3d>& local, const std::vector<double>& weights) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Monomials b = Monomials::Zero();
  for (std::size_t i = 0; i < local.size(); ++i) {
    if (weights[i] <= 0) continue;
    const Monomials m = MonomialsAt(local[i].x(), local[i].y());
    a.noalias() += weights[i] * m * m.transpose();
    b += weights[i] * local[i].z() * m;
  }
  HeightFit fit;
  const Eigen::LDLT<Eigen::Matrix3d> solver(a);
  // A neighbourhood along one line only (one laser step) cannot carry a plane.
  if (solver.info() != Eigen::Success || solver.rcond() < 1e-6) return fit;
  fit.c = solver.solve(b);
  fit.ok = fit.c.allFinite();
  return fit;
}

// Tukey's biweight of every residual, with the scale 1.4826 x their median absolute value.
void TukeyWeights(const std::vector<Eigen::Vector3d>& local, const HeightFit& fit, const std::vector<double>& spatial,
                  float tukey_sigmas, std::vector<double>* weights) {
  thread_local std::vector<double> residual, magnitude;
  residual.resize(local.size());
  magnitude.clear();
  for (std::size_t i = 0; i < local.size(); ++i) {
    residual[i] = local[i].z() - MonomialsAt(local[i].x(), local[i].y()).dot(fit.c);
    if (spatial[i] > 0) magnitude.push_back(std::abs(residual[i]));
  }
  auto middle = magnitude.begin() + magnitude.size() / 2;
  std::nth_element(magnitude.begin(), middle, magnitude.end());
  const double limit = tukey_sigmas * std::max(kMinSigmaMm, 1.4826 * *middle);
  for (std::size_t i = 0; i < local.size(); ++i) {
    const double t = residual[i] / limit;
    (*weights)[i] = std::abs(t) < 1 ? spatial[i] * (1 - t * t) * (1 - t * t) : 0.0;
  }
}

struct Projected {
  Eigen::Vector3d position, normal;
};

// One query: the robust height field over its neighbourhood, and the query moved onto it.
Projected ProjectOne(const Eigen::Vector3d& query, const std::vector<Eigen::Vector3d>& offsets,
                     const std::vector<double>& spatial, const SurfaceProjectionOptions& o) {
  if (std::count_if(spatial.begin(), spatial.end(), [](double w) { return w > 0; }) < o.min_points)
    return {query, Eigen::Vector3d::Zero()};
  const LocalFrame f = PrincipalFrame(offsets, spatial, query);
  const double scale = 1.0 / o.radius_mm;
  thread_local std::vector<Eigen::Vector3d> local;
  thread_local std::vector<double> weights;
  local.resize(offsets.size());
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    const Eigen::Vector3d d = query + offsets[i] - f.origin;
    local[i] = {f.e1.dot(d) * scale, f.e2.dot(d) * scale, f.n.dot(d)};
  }
  weights = spatial;
  HeightFit fit = FitHeights(local, weights);
  if (!fit.ok) return {query, Eigen::Vector3d::Zero()};
  for (int it = 1; it <= o.robust_iterations; ++it) {
    TukeyWeights(local, fit, spatial, o.tukey_sigmas, &weights);
    const HeightFit refit = FitHeights(local, weights);
    if (!refit.ok) break;
    fit = refit;
  }
  const Eigen::Vector3d q = query - f.origin;
  const double u = f.e1.dot(q) * scale, v = f.e2.dot(q) * scale;
  const double height = MonomialsAt(u, v).dot(fit.c);
  // The plane's normal: n minus the height field's gradient (in mm per mm).
  const double dh_du = fit.c(1) * scale, dh_dv = fit.c(2) * scale;
  return {f.origin + u / scale * f.e1 + v / scale * f.e2 + height * f.n, (f.n - dh_du * f.e1 - dh_dv * f.e2).normalized()};
}

}  // namespace

std::string SurfaceProjectionOptions::Validate() const {
  if (!(radius_mm > 0.01f && radius_mm < 50)) return "radius_mm must be in (0.01, 50) mm";
  if (min_points < 3) return "min_points must be at least 3 (a plane has three coefficients)";
  if (robust_iterations < 0 || robust_iterations > 20) return "robust_iterations must be in 0..20";
  if (!(tukey_sigmas >= 1 && tukey_sigmas <= 20)) return "tukey_sigmas must be in [1, 20]";
  return {};
}

SurfaceProjection ProjectOntoLocalSurface(const std::vector<Eigen::Vector3f>& queries, const PointTree& samples,
                                          const std::vector<float>& sample_weights, const SurfaceProjectionOptions& o) {
  if (const std::string bad = o.Validate(); !bad.empty()) throw InputError("surface projection options: " + bad);
  if (!sample_weights.empty() && sample_weights.size() != samples.size())
    throw InputError("surface projection: " + std::to_string(sample_weights.size()) + " sample weights for " +
                     std::to_string(samples.size()) + " samples");
  SurfaceProjection out;
  out.positions_mm = queries;
  out.normals.assign(queries.size(), Eigen::Vector3f::Zero());
  std::size_t fitted = 0;
  const double radius_sq = double(o.radius_mm) * o.radius_mm;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : fitted)
  for (std::int64_t q = 0; q < std::int64_t(queries.size()); ++q) {
    thread_local std::vector<std::int32_t> near;
    thread_local std::vector<Eigen::Vector3d> offsets;
    thread_local std::vector<double> spatial;
    samples.Radius(queries[q], o.radius_mm, &near);
    if (int(near.size()) < o.min_points) continue;
    const Eigen::Vector3d query = queries[q].cast<double>();
    offsets.resize(near.size());
    spatial.resize(near.size());
    for (std::size_t i = 0; i < near.size(); ++i) {
      offsets[i] = samples.points()[near[i]].cast<double>() - query;
      const double falloff = std::max(0.0, 1 - offsets[i].squaredNorm() / radius_sq);  // Wendland-like, smooth at r
      spatial[i] = falloff * falloff * (sample_weights.empty() ? 1.0 : sample_weights[near[i]]);
    }
    const Projected p = ProjectOne(query, offsets, spatial, o);
    if (p.normal.isZero() || !p.position.allFinite()) continue;
    out.positions_mm[q] = p.position.cast<float>();
    out.normals[q] = p.normal.cast<float>();
    ++fitted;
  }
  out.fitted = fitted;
  return out;
}

}  // namespace colorscan::core
