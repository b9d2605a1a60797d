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

// Below this sum of r + g + b (8-bit) a point's chromaticity is mostly noise (a dark lacquer's
// color of a few DN): it takes no part in the chromaticity term.
constexpr int kMinChromaticitySum = 60;

// The luminance's and the chromaticity's gradients in each tangent plane: least squares over the
// 10 nearest neighbours of d . P(q_j - q) = I_j - I_q with n . d = 0 (Park et al. 2017, Eq. 10),
// one normal-equation matrix for all three channels.
void ColorGradients(Target* t) {
  const std::size_t n = t->cloud.size();
  t->luma.resize(n);
  t->gradient.assign(n, Eigen::Vector3f::Zero());
  t->chroma.resize(n);
  t->chroma_gradient.assign(n, Eigen::Matrix<float, 2, 3>::Zero());
  t->chroma_valid.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Rgb8& c = t->cloud.colors[i];
    t->luma[i] = Luminance(c);
    t->chroma[i] = Chromaticity(c);
    t->chroma_valid[i] = int(c[0]) + int(c[1]) + int(c[2]) >= kMinChromaticitySum;
  }
#pragma omp parallel for schedule(dynamic, 512)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    std::vector<std::int32_t> near;
    t->tree.Knn(t->cloud.positions_mm[i], 10, &near, nullptr);
    const Eigen::Vector3d q = t->cloud.positions_mm[i].cast<double>(), nq = t->cloud.normals[i].cast<double>();
    Eigen::Matrix3d a = 10.0 * nq * nq.transpose();  // the n . d = 0 constraint, weighted
    Eigen::Matrix3d a_chroma = a;                     // over the neighbours bright enough only
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, 2> b_chroma = Eigen::Matrix<double, 3, 2>::Zero();
    for (const auto j : near) {
      if (std::size_t(j) == std::size_t(i)) continue;
      Eigen::Vector3d d = t->cloud.positions_mm[j].cast<double>() - q;
      d -= nq * nq.dot(d);
      a += d * d.transpose();
      b += d * double(t->luma[j] - t->luma[i]);
      if (!t->chroma_valid[j]) continue;
      a_chroma += d * d.transpose();
      b_chroma += d * (t->chroma[j] - t->chroma[i]).cast<double>().transpose();
    }
    const Eigen::Vector3d g = a.ldlt().solve(b);
    if (g.allFinite()) t->gradient[i] = g.cast<float>();
    if (!t->chroma_valid[i]) continue;
    const Eigen::Matrix<double, 3, 2> gc = a_chroma.ldlt().solve(b_chroma);
    if (gc.allFinite()) t->chroma_gradient[i] = gc.transpose().cast<float>();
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
  Eigen::Vector2f source_chroma;
  bool chroma = false;  // both points bright enough for the chromaticity term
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
  const bool chroma = colored && !s.chroma.empty() && !t.chroma.empty();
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
    pairs[k] = {p.cast<double>(), q, colored ? Luminance(source.colors[i]) : 0.0f,
                chroma ? s.chroma[i] : Eigen::Vector2f::Zero(), chroma && s.chroma_valid[i] && t.chroma_valid[q]};
    ok[k] = 1;
  }
  std::vector<Pair> kept;
  kept.reserve(sample.size());
  for (std::size_t k = 0; k < sample.size(); ++k)
    if (ok[k]) kept.push_back(pairs[k]);
  return kept;
}

// The pair's geometric residual (mm) and its gradient in p: to the target's quadric when asked
// and fitted, else to its tangent plane.
double GeometricResidual(const Pair& pr, const Target& t, bool quadric, Eigen::Vector3d* gradient) {
  const Eigen::Vector3d q = t.cloud.positions_mm[pr.q].cast<double>(), n = t.cloud.normals[pr.q].cast<double>();
  if (quadric && !t.quadrics.empty()) return QuadricResidual(t.quadrics[pr.q], q, n, pr.p, gradient);
  *gradient = n;
  return n.dot(pr.p - q);
}

// What one Gauss-Newton step weighs (IcpOptions, per level).
struct StepTerms {
  double lambda = 0;         // the luminance term's share
  double gain = 1;           // target over source luminance
  double scale_mm = 1;       // the geometric residual's Cauchy scale
  bool quadric = false;      // distances to the target's quadric instead of its plane
  double chroma_weight = 0;  // mu of the chromaticity term (0: off)
  double chroma_scale = 0.03;
};

// The chromaticity term of one pair: residual X_q(p on q's plane) - X_p (Park et al. 2017,
// Eq. 9 with chromaticity for intensity) and its Jacobian for the left increment [w, t].
void AddChromaticity(const Pair& pr, const Target& t, double on_plane_offset_mm, const StepTerms& terms, double robust,
                     Matrix6d* a, Vector6d* b, Matrix6d* information) {
  const Eigen::Vector3d q = t.cloud.positions_mm[pr.q].cast<double>(), n = t.cloud.normals[pr.q].cast<double>();
  const Eigen::Matrix<double, 2, 3> d = t.chroma_gradient[pr.q].cast<double>();
  const Eigen::Vector3d on_plane = pr.p - n * on_plane_offset_mm;
  const Eigen::Vector2d rc = t.chroma[pr.q].cast<double>() + d * (on_plane - q) - pr.source_chroma.cast<double>();
  const double u = rc.norm() / terms.chroma_scale;
  const double w = terms.chroma_weight * robust / (1.0 + u * u);  // Cauchy on the color difference too
  for (int c = 0; c < 2; ++c) {
    const Eigen::Vector3d g = d.row(c).transpose();
    Vector6d jc;
    jc << pr.p.cross(g), g;
    *a += w * jc * jc.transpose();
    *b += w * jc * rc(c);
    *information += w * jc * jc.transpose();
  }
}

// One Gauss-Newton step of the joint objective; returns the left increment [w, t].
Vector6d SolveStep(const std::vector<Pair>& pairs, const Target& t, const StepTerms& terms, Matrix6d* information) {
  Matrix6d a = Matrix6d::Zero();
  Vector6d b = Vector6d::Zero();
  information->setZero();
  const double lambda = terms.lambda;
  const double wg = std::sqrt(1 - lambda), wc = std::sqrt(lambda);
  for (const Pair& pr : pairs) {
    const Eigen::Vector3d q = t.cloud.positions_mm[pr.q].cast<double>(), n = t.cloud.normals[pr.q].cast<double>();
    Eigen::Vector3d gradient;
    const double rg = GeometricResidual(pr, t, terms.quadric, &gradient);
    const double robust = 1.0 / (1.0 + (rg / terms.scale_mm) * (rg / terms.scale_mm));  // Cauchy weight
    Vector6d jg;
    jg << pr.p.cross(gradient), gradient;
    a += robust * wg * wg * jg * jg.transpose();
    b += robust * wg * wg * jg * rg;
    *information += jg * jg.transpose();
    if (lambda > 0) {
      const Eigen::Vector3d d = t.gradient[pr.q].cast<double>();
      const Eigen::Vector3d on_plane = pr.p - n * rg;
      const double rc = (t.luma[pr.q] + d.dot(on_plane - q)) - terms.gain * pr.source_luma;
      Vector6d jc;
      jc << pr.p.cross(d), d;
      a += robust * wc * wc * jc * jc.transpose();
      b += robust * wc * wc * jc * rc;
    }
    if (terms.chroma_weight > 0 && pr.chroma) AddChromaticity(pr, t, rg, terms, robust, &a, &b, information);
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
  if (cloud.has_colors() && cloud.has_normals()) ColorGradients(this);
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
    StepTerms terms;
    terms.lambda = lambda;
    terms.scale_mm = level.robust_scale_mm > 0 ? level.robust_scale_mm : level.max_distance_mm / 3.0;
    terms.quadric = quadric;
    terms.chroma_weight = level.chromaticity && colored ? o.chromaticity_weight : 0.0;
    terms.chroma_scale = o.chromaticity_robust_scale;
    std::vector<Pair> pairs;
    for (int it = 0; it < level.max_iterations; ++it) {
      pairs = FindPairs(source, sample, target, result.target_from_source, level.max_distance_mm, min_cos,
                        o.drop_boundary_pairs);
      if (pairs.size() < 6) break;
      if (use_color) result.gain = Gain(pairs, target);
      terms.gain = result.gain;
      const Vector6d x = SolveStep(pairs, target, terms, &result.information);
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
