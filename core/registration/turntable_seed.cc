#include "core/registration/turntable_seed.h"

#include <algorithm>

namespace colorscan::core {
namespace {

Eigen::Vector3d Centroid(const PointCloud& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.positions_mm) sum += p.cast<double>();
  return cloud.empty() ? sum : Eigen::Vector3d(sum / double(cloud.size()));
}

PoseGraphEdge PriorEdge(const TurntableSeed& seed, int i, int j) {
  PoseGraphEdge e;
  e.i = i, e.j = j;
  e.i_from_j = seed.model_from_frame[i].inverse() * seed.model_from_frame[j];
  const double scale = seed.icp_noise_mm * seed.icp_noise_mm;
  const double rotation_sd_rad = seed.prior_rotation_sd_deg * M_PI / 180;
  e.information.setZero();
  e.information.diagonal() << Eigen::Vector3d::Constant(scale / (rotation_sd_rad * rotation_sd_rad)),
      Eigen::Vector3d::Constant(scale / (seed.prior_translation_sd_mm * seed.prior_translation_sd_mm));
  e.weight = 0;  // the spanning tree prefers measured edges
  return e;
}

}  // namespace

TurntableSeed SeedFromTurntable(const TurntableAxis& axis, const std::vector<int>& steps) {
  TurntableSeed seed;
  // Frame f's points are the object turned from step 0 to step f: turning them back from
  // step f to step 0 puts them where frame 0 (the model frame) has them.
  for (const int step : steps) seed.model_from_frame.push_back(axis.Motion(step, steps.empty() ? 0 : steps.front()));
  return seed;
}

std::optional<Eigen::Isometry3d> PairSeed(const std::optional<TurntableSeed>& seed, int i, int j) {
  if (!seed || std::size_t(std::max(i, j)) >= seed->model_from_frame.size()) return std::nullopt;
  return seed->model_from_frame[i].inverse() * seed->model_from_frame[j];
}

bool SeedHeld(const Eigen::Isometry3d& seed_pose, const Eigen::Isometry3d& refined, const PointCloud& target,
              const TurntableSeed& seed) {
  const Eigen::Isometry3d correction = refined * seed_pose.inverse();
  return RotationAngleDeg(correction) <= seed.max_correction_deg &&
         TranslationAtMm(correction, Centroid(target)) <= seed.max_correction_mm;
}

PoseGraphResult OptimizeWithTurntablePriors(const std::vector<Eigen::Isometry3d>& initial,
                                            std::vector<PoseGraphEdge>* edges, const PoseGraphOptions& options,
                                            const std::optional<TurntableSeed>& seed,
                                            const std::vector<std::pair<int, int>>& held_pairs) {
  if (!seed || !seed->priors || held_pairs.empty()) return OptimizePoseGraph(initial, edges, options);
  std::vector<PoseGraphEdge> all = *edges;
  for (const auto& [i, j] : held_pairs)
    if (std::size_t(std::max(i, j)) < seed->model_from_frame.size()) all.push_back(PriorEdge(*seed, i, j));
  PoseGraphResult result = OptimizePoseGraph(initial, &all, options);
  for (std::size_t e = edges->size(); e < all.size(); ++e)  // the counts are of measured edges
    all[e].kept ? --result.edges_kept : --result.edges_dropped;
  all.resize(edges->size());
  *edges = std::move(all);
  return result;
}

std::string TurntableSeedWarning(int frames, const std::vector<std::pair<int, int>>& held_pairs) {
  if (frames < 2) return {};
  int consecutive = 0;
  for (const auto& [i, j] : held_pairs) consecutive += j == i + 1;
  if (2 * consecutive >= frames - 1) return {};
  return "the turntable's seeds held for " + std::to_string(consecutive) + " of " + std::to_string(frames - 1) +
         " consecutive frame pairs: the calibrated turntable axis does not match this scan (calibrate turntable "
         "again); the frames were registered by their features";
}

}  // namespace colorscan::core
