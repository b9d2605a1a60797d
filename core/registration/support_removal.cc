#include "core/registration/support_removal.h"

#include <cmath>
#include <random>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "core/common/errors.h"
#include "core/registration/cloud_geometry.h"

namespace colorscan::core {
namespace {

using Cell = Eigen::Vector3i;

std::uint64_t CellKey(const Cell& c) {
  auto part = [](int v) { return std::uint64_t(std::int64_t(v) + (1 << 20)) & 0x1FFFFF; };
  return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
}

Cell CellOf(const Eigen::Vector3f& p, float voxel_mm) {
  return Cell(int(std::floor(p.x() / voxel_mm)), int(std::floor(p.y() / voxel_mm)), int(std::floor(p.z() / voxel_mm)));
}

// Per frame, which points most other frames also have. One map from cell to the set of frames
// (a bit each) with a point in it; a point's cell and its 26 neighbours are OR-ed, so "within
// about a cell" costs 27 look-ups whatever the number of frames. Frames past the 64th are
// tested against the first 64.
std::vector<std::vector<bool>> StaticMasks(const std::vector<PointCloud>& frames, const SupportRemovalOptions& o) {
  const std::size_t tracked = std::min<std::size_t>(frames.size(), 64);
  std::unordered_map<std::uint64_t, std::uint64_t> frames_in_cell;
  for (std::size_t f = 0; f < tracked; ++f)
    for (const auto& p : frames[f].positions_mm) frames_in_cell[CellKey(CellOf(p, o.voxel_mm))] |= std::uint64_t(1) << f;
  const int needed = std::max(1, int(std::ceil(o.static_share * double(tracked - 1))));
  std::vector<std::vector<bool>> masks(frames.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t f = 0; f < frames.size(); ++f) {
    masks[f].assign(frames[f].size(), false);
    const std::uint64_t self = f < tracked ? std::uint64_t(1) << f : 0;
    std::unordered_map<std::uint64_t, bool> verdict;  // per cell of this frame
    for (std::size_t i = 0; i < frames[f].size(); ++i) {
      const Cell c = CellOf(frames[f].positions_mm[i], o.voxel_mm);
      const auto [it, added] = verdict.try_emplace(CellKey(c), false);
      if (added) {
        std::uint64_t seen = 0;
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz)
              if (const auto cell = frames_in_cell.find(CellKey(c + Cell(dx, dy, dz))); cell != frames_in_cell.end())
                seen |= cell->second;
        it->second = __builtin_popcountll(seen & ~self) >= needed;
      }
      masks[f][i] = it->second;
    }
  }
  return masks;
}

// The plane n.x + d = 0 through most of `points` (RANSAC on three points, then a least-squares
// refit on the inliers).
std::optional<Eigen::Vector4d> DominantPlane(const std::vector<Eigen::Vector3f>& points, const SupportRemovalOptions& o) {
  if (points.size() < 50) return std::nullopt;
  std::mt19937 random(12345);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  std::size_t best_count = 0;
  Eigen::Vector4d best = Eigen::Vector4d::Zero();
  for (int it = 0; it < o.ransac_iterations; ++it) {
    const Eigen::Vector3d a = points[pick(random)].cast<double>(), b = points[pick(random)].cast<double>(),
                          c = points[pick(random)].cast<double>();
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-6) continue;
    n.normalize();
    const double d = -n.dot(a);
    std::size_t count = 0;
    for (const auto& p : points) count += std::abs(n.dot(p.cast<double>()) + d) < o.plane_inlier_mm;
    if (count > best_count) best_count = count, best << n, d;
  }
  if (double(best_count) < o.min_plane_share * double(points.size())) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> inliers;
  for (const auto& p : points)
    if (std::abs(best.head<3>().dot(p.cast<double>()) + best.w()) < o.plane_inlier_mm) inliers.push_back(p.cast<double>());
  for (const auto& p : inliers) mean += p;
  mean /= double(inliers.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : inliers) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d n = eigen.eigenvectors().col(0);
  return Eigen::Vector4d(n.x(), n.y(), n.z(), -n.dot(mean));
}

}  // namespace

std::string SupportRemovalOptions::Validate() const {
  if (!(voxel_mm > 0.01f && voxel_mm < 100)) return "voxel_mm must be in (0.01, 100) mm";
  if (!(static_share > 0 && static_share <= 1)) return "static_share must be in (0, 1]";
  if (!(plane_margin_mm >= 0 && plane_margin_mm < 100)) return "plane_margin_mm must be in [0, 100) mm";
  if (ransac_iterations < 1) return "ransac_iterations must be at least 1";
  if (!(plane_inlier_mm > 0)) return "plane_inlier_mm must be positive";
  if (!(min_plane_share > 0 && min_plane_share <= 1)) return "min_plane_share must be in (0, 1]";
  return {};
}

SupportModel RemoveSupport(std::vector<PointCloud>* frames, const SupportRemovalOptions& options) {
  if (const std::string bad = options.Validate(); !bad.empty()) throw InputError("support removal: " + bad);
  SupportModel model;
  model.static_points.assign(frames->size(), 0);
  model.removed_points.assign(frames->size(), 0);
  if (frames->size() < 3) return model;
  const auto masks = StaticMasks(*frames, options);

  std::vector<Eigen::Vector3f> static_points;
  Eigen::Vector3d moving_mean = Eigen::Vector3d::Zero();
  std::size_t moving = 0;
  for (std::size_t f = 0; f < frames->size(); ++f)
    for (std::size_t i = 0; i < masks[f].size(); ++i) {
      if (masks[f][i]) {
        ++model.static_points[f];
        if (i % 4 == 0) static_points.push_back((*frames)[f].positions_mm[i]);  // a sample is plenty for a plane
      } else {
        moving_mean += (*frames)[f].positions_mm[i].cast<double>();
        ++moving;
      }
    }
  model.plane = DominantPlane(static_points, options);
  if (model.plane && moving > 0) {
    moving_mean /= double(moving);
    // Turn the normal to the object's side: the moving points' mean lies above the support.
    if (model.plane->head<3>().dot(moving_mean) + model.plane->w() < 0) *model.plane = -*model.plane;
  }
  for (std::size_t f = 0; f < frames->size(); ++f) {
    PointCloud& frame = (*frames)[f];
    std::vector<bool> keep(frame.size(), true);
    for (std::size_t i = 0; i < frame.size(); ++i) {
      bool support = masks[f][i];
      if (model.plane)
        support = support || model.plane->head<3>().dot(frame.positions_mm[i].cast<double>()) + model.plane->w() <
                                 options.plane_margin_mm;
      keep[i] = !support;
      model.removed_points[f] += support;
    }
    frame = Subset(frame, keep);
  }
  return model;
}

}  // namespace colorscan::core
