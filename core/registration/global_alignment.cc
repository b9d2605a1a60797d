#include "core/registration/global_alignment.h"

#include <algorithm>
#include <random>

#include "core/registration/cloud_geometry.h"
#include "core/registration/kabsch.h"

namespace colorscan::core {
namespace {

struct Hypothesis {
  Eigen::Isometry3d transform;
  int inliers = 0;
};

using Matches = std::vector<std::pair<std::int32_t, std::int32_t>>;

int CountInliers(const std::vector<Eigen::Vector3d>& s, const std::vector<Eigen::Vector3d>& t,
                 const Eigen::Isometry3d& transform, double inlier_sq, std::vector<int>* which) {
  int count = 0;
  if (which) which->clear();
  for (std::size_t m = 0; m < s.size(); ++m)
    if ((transform * s[m] - t[m]).squaredNorm() < inlier_sq) {
      ++count;
      if (which) which->push_back(int(m));
    }
  return count;
}

bool EdgesAgree(const std::vector<Eigen::Vector3d>& s, const std::vector<Eigen::Vector3d>& t, const int idx[3],
                double ratio) {
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const double ls = (s[idx[a]] - s[idx[b]]).norm(), lt = (t[idx[a]] - t[idx[b]]).norm();
    if (ls < ratio * lt || lt < ratio * ls || ls < 1e-6) return false;
  }
  return true;
}

}  // namespace

bool ColorsAgree(const Rgb8& source, const Rgb8& target, float gain) {
  const float ls = gain * Luminance(source), lt = Luminance(target);
  if (ls < 0.06f && lt < 0.06f) return true;  // both dark: their chromaticity is mostly noise
  if (ls > 1.4f * lt + 0.02f || lt > 1.4f * ls + 0.02f) return false;
  const auto chroma = [](const Rgb8& c) {
    const float sum = float(c[0]) + float(c[1]) + float(c[2]) + 1.0f;
    return Eigen::Vector2f(float(c[0]) / sum, float(c[1]) / sum);
  };
  return (chroma(source) - chroma(target)).norm() < 0.04f;
}

double Overlap(const PointCloud& source, const PointTree& target_tree, const Eigen::Isometry3d& target_from_source,
               float distance_mm, int stride) {
  if (source.empty()) return 0;
  const Eigen::Isometry3f t = target_from_source.cast<float>();
  std::size_t near = 0, total = 0;
  for (std::size_t i = 0; i < source.size(); i += std::size_t(std::max(stride, 1))) {
    float d2 = 0;
    target_tree.Nearest(t * source.positions_mm[i], &d2);
    near += d2 < distance_mm * distance_mm;
    ++total;
  }
  return double(near) / double(total);
}

double ColorConsistentOverlap(const PointCloud& source, const PointCloud& target, const PointTree& target_tree,
                              const Eigen::Isometry3d& target_from_source, float distance_mm, int stride) {
  if (!source.has_colors() || !target.has_colors()) return Overlap(source, target_tree, target_from_source, distance_mm, stride);
  if (source.empty()) return 0;
  const Eigen::Isometry3f t = target_from_source.cast<float>();
  std::vector<std::pair<std::int32_t, std::int32_t>> near;  // (source, target)
  std::size_t total = 0;
  double source_luma = 0, target_luma = 0;
  for (std::size_t i = 0; i < source.size(); i += std::size_t(std::max(stride, 1)), ++total) {
    float d2 = 0;
    const std::int32_t q = target_tree.Nearest(t * source.positions_mm[i], &d2);
    if (q < 0 || d2 >= distance_mm * distance_mm) continue;
    near.emplace_back(std::int32_t(i), q);
    source_luma += Luminance(source.colors[i]), target_luma += Luminance(target.colors[q]);
  }
  if (near.empty()) return 0;
  // One gain for the pair (frames may differ in exposure), then each point's color against it.
  const float gain = source_luma > 1e-6 ? float(target_luma / source_luma) : 1.0f;
  std::size_t agree = 0;
  for (const auto& [i, q] : near) agree += ColorsAgree(source.colors[i], target.colors[q], gain);
  return double(agree) / double(total);
}

GlobalAlignment AlignGlobally(const PointCloud& source, const Features& source_features, const PointCloud& target,
                              const Features& target_features, const PointTree& target_tree,
                              const GlobalAlignmentOptions& o) {
  GlobalAlignment result;
  const Matches matches = MutualMatches(source_features.descriptors, target_features.descriptors);
  result.matches = int(matches.size());
  if (matches.size() < 3) return result;
  std::vector<Eigen::Vector3d> s, t;
  for (const auto& [a, b] : matches) {
    s.push_back(source.positions_mm[source_features.keypoints[a]].cast<double>());
    t.push_back(target.positions_mm[target_features.keypoints[b]].cast<double>());
  }
  std::mt19937 random(o.seed);
  std::uniform_int_distribution<int> pick(0, int(matches.size()) - 1);
  const double inlier_sq = double(o.inlier_mm) * o.inlier_mm;
  std::vector<Hypothesis> best;  // the best few, by inlier count
  for (int it = 0; it < o.max_iterations; ++it) {
    const int idx[3] = {pick(random), pick(random), pick(random)};
    if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2] || !EdgesAgree(s, t, idx, o.edge_ratio)) continue;
    bool ok = false;
    const Eigen::Isometry3d transform = Kabsch({s[idx[0]], s[idx[1]], s[idx[2]]}, {t[idx[0]], t[idx[1]], t[idx[2]]}, nullptr, &ok);
    if (!ok) continue;
    const int inliers = CountInliers(s, t, transform, inlier_sq, nullptr);
    if (inliers < 3 || (int(best.size()) == o.verified_hypotheses && inliers <= best.back().inliers)) continue;
    best.push_back({transform, inliers});
    std::sort(best.begin(), best.end(), [](const Hypothesis& x, const Hypothesis& y) { return x.inliers > y.inliers; });
    if (int(best.size()) > o.verified_hypotheses) best.pop_back();
  }
  // Refit each candidate on its inliers, then keep the one that overlaps the target most.
  std::vector<int> which;
  for (const Hypothesis& h : best) {
    CountInliers(s, t, h.transform, inlier_sq, &which);
    std::vector<Eigen::Vector3d> si, ti;
    for (const int m : which) si.push_back(s[m]), ti.push_back(t[m]);
    bool ok = false;
    const Eigen::Isometry3d refined = Kabsch(si, ti, nullptr, &ok);
    const Eigen::Isometry3d candidate = ok ? refined : h.transform;
    // By overlap whose colors agree: on a nearly symmetric object a half turn overlaps as well
    // as the right pose (geometry alone picks either), but then paint lands on other paint.
    const double score = ColorConsistentOverlap(source, target, target_tree, candidate, o.fitness_mm, 2);
    if (score > result.color_fitness) {
      result.color_fitness = score;
      result.fitness = Overlap(source, target_tree, candidate, o.fitness_mm, 2);
      result.target_from_source = candidate;
      result.inliers = CountInliers(s, t, candidate, inlier_sq, nullptr);
      result.found = true;
    }
  }
  return result;
}

}  // namespace colorscan::core
