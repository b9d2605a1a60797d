#include "core/registration/support_removal.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <unordered_set>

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

// Per frame, which points at least `share` of the other frames also have, each frame's points
// first moved by its pose in `moved_by` (identity when empty). One map from cell to the set of
// frames (a bit each) with a point in it; a point's cell and its 26 neighbours are OR-ed, so
// "within about a cell" costs 27 look-ups whatever the number of frames. Frames past the 64th
// are tested against the first 64.
std::vector<std::vector<bool>> SharedMasks(const std::vector<PointCloud>& frames, float voxel_mm, double share,
                                           const std::vector<Eigen::Isometry3d>& moved_by) {
  auto at = [&](std::size_t f, std::size_t i) -> Eigen::Vector3f {
    const Eigen::Vector3f& p = frames[f].positions_mm[i];
    return moved_by.empty() ? p : Eigen::Vector3f((moved_by[f] * p.cast<double>()).cast<float>());
  };
  const std::size_t tracked = std::min<std::size_t>(frames.size(), 64);
  std::unordered_map<std::uint64_t, std::uint64_t> frames_in_cell;
  for (std::size_t f = 0; f < tracked; ++f)
    for (std::size_t i = 0; i < frames[f].size(); ++i) frames_in_cell[CellKey(CellOf(at(f, i), voxel_mm))] |= std::uint64_t(1) << f;
  const int needed = std::max(1, int(std::ceil(share * double(tracked - 1))));
  std::vector<std::vector<bool>> masks(frames.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t f = 0; f < frames.size(); ++f) {
    masks[f].assign(frames[f].size(), false);
    const std::uint64_t self = f < tracked ? std::uint64_t(1) << f : 0;
    std::unordered_map<std::uint64_t, bool> verdict;  // per cell of this frame
    for (std::size_t i = 0; i < frames[f].size(); ++i) {
      const Cell c = CellOf(at(f, i), voxel_mm);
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

bool NearCell(const std::unordered_set<std::uint64_t>& cells, const Cell& c) {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (cells.count(CellKey(c + Cell(dx, dy, dz)))) return true;
  return false;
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
  if (!(band_min_normal_angle_deg >= 0 && band_min_normal_angle_deg <= 90)) return "band_min_normal_angle_deg must be in [0, 90]";
  if (!(connect_mm > 0.01f && connect_mm < 100)) return "connect_mm must be in (0.01, 100) mm";
  if (!(platter_share > 0 && platter_share <= 1)) return "platter_share must be in (0, 1]";
  if (!(under_object_mm >= 0 && under_object_mm < 10)) return "under_object_mm must be in [0, 10) mm";
  return {};
}

namespace {

// The support's classes of a frame's points against the fitted top plane.
struct FrameVerdict {
  std::vector<bool> keep;
  std::size_t band_kept = 0;
};

// Step 3 of the header: which points of the band next to the plane belong to the object. The
// static test cannot tell there: the support's own points lie within a cell of any point up to
// about two cells above the plane in the frames where the object stands elsewhere. So any point
// of the band (up to the margin plus two static cells) whose normal lies across the plane's
// joins the object when it is within about connect_mm of the object's points, grown a few times
// so a wall reaching down to the plane joins from its top.
void KeepTheObjectsBand(const PointCloud& frame, const std::vector<double>& height_mm, const Eigen::Vector3d& plane_normal,
                        const SupportRemovalOptions& o, FrameVerdict* verdict) {
  if (!frame.has_normals()) return;
  const double max_cos = std::cos(o.band_min_normal_angle_deg * M_PI / 180);
  const double band_top_mm = o.plane_margin_mm + 2 * o.voxel_mm;
  std::unordered_set<std::uint64_t> object_cells;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> low_object;  // kept points up to 2 mm above the band
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const std::uint64_t key = CellKey(CellOf(frame.positions_mm[i], o.connect_mm));
    if (verdict->keep[i]) {
      object_cells.insert(key);
      if (height_mm[i] < band_top_mm + 2) low_object[key].push_back(i);
    } else if (height_mm[i] > -o.plane_inlier_mm && height_mm[i] < band_top_mm) {
      candidates.push_back(i);
    }
  }
  // Across the plane's normal, or right under the object's points (a wall going straight down:
  // at its foot the normals, taken over neighbourhoods that hold the support too, tilt up).
  auto wall_like = [&](std::size_t i) {
    if (std::abs(frame.normals[i].cast<double>().dot(plane_normal)) < max_cos) return true;
    const Eigen::Vector3d p = frame.positions_mm[i].cast<double>();
    const Cell c = CellOf(frame.positions_mm[i], o.connect_mm);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (const auto it = low_object.find(CellKey(c + Cell(dx, dy, dz))); it != low_object.end())
            for (const std::size_t j : it->second) {
              const Eigen::Vector3d d = frame.positions_mm[j].cast<double>() - p;
              const double up = d.dot(plane_normal);
              if (up > 0 && (d - up * plane_normal).norm() < o.under_object_mm) return true;
            }
    return false;
  };
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(), [&](std::size_t i) { return !wall_like(i); }),
                   candidates.end());
  for (int round = 0; round < 4 && !candidates.empty(); ++round) {
    std::vector<std::size_t> rest;
    std::vector<std::uint64_t> joined;
    for (const std::size_t i : candidates) {
      const Cell c = CellOf(frame.positions_mm[i], o.connect_mm);
      if (NearCell(object_cells, c)) verdict->keep[i] = true, ++verdict->band_kept, joined.push_back(CellKey(c));
      else rest.push_back(i);
    }
    if (joined.empty()) break;
    object_cells.insert(joined.begin(), joined.end());
    candidates.swap(rest);
  }
}

// Static points above the band that are the object's own: a part of the object that lands where
// it was in most other frames (the rim of a vase turned about its own axis) is static too. Such
// a static patch is joined, cell to cell (connect_mm), into pieces; a piece that touches more of
// the object's moving points than of the support's points is the object's, the rest (a fixed
// background, which meets the support or nothing) stays support.
void KeepTheObjectsStaticParts(const PointCloud& frame, const std::vector<bool>& candidate, const SupportRemovalOptions& o,
                               FrameVerdict* verdict) {
  std::unordered_set<std::uint64_t> object_cells, support_cells;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> static_cells;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const std::uint64_t key = CellKey(CellOf(frame.positions_mm[i], o.connect_mm));
    if (candidate[i]) static_cells[key].push_back(i);
    else (verdict->keep[i] ? object_cells : support_cells).insert(key);
  }
  std::unordered_set<std::uint64_t> visited;
  for (const auto& [start, unused] : static_cells) {
    if (!visited.insert(start).second) continue;
    std::vector<std::uint64_t> piece{start};
    long touches = 0;  // cells next to the object's points minus those next to the support's
    for (std::size_t k = 0; k < piece.size(); ++k) {
      const Cell c = CellOf(frame.positions_mm[static_cells.at(piece[k]).front()], o.connect_mm);
      touches += long(NearCell(object_cells, c)) - long(NearCell(support_cells, c));
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const std::uint64_t next = CellKey(c + Cell(dx, dy, dz));
            if (static_cells.count(next) && visited.insert(next).second) piece.push_back(next);
          }
    }
    if (touches <= 0) continue;
    for (const std::uint64_t key : piece)
      for (const std::size_t i : static_cells.at(key)) verdict->keep[i] = true;
  }
}

FrameVerdict ClassifyFrame(const PointCloud& frame, const std::vector<bool>& world_static, const std::vector<bool>* turning,
                           const std::optional<Eigen::Vector4d>& plane, const SupportRemovalOptions& o) {
  FrameVerdict verdict;
  verdict.keep.assign(frame.size(), false);
  std::vector<double> height_mm(frame.size(), 1e300);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    // Static in the world is support, unless on a turntable it also turns with the platter.
    const bool background = world_static[i] && !(turning && (*turning)[i]);
    if (plane) height_mm[i] = plane->head<3>().dot(frame.positions_mm[i].cast<double>()) + plane->w();
    verdict.keep[i] = !background && height_mm[i] >= o.plane_margin_mm;
  }
  if (plane && o.keep_static_parts_of_object) {
    std::vector<bool> static_above(frame.size());
    for (std::size_t i = 0; i < frame.size(); ++i) static_above[i] = !verdict.keep[i] && height_mm[i] >= o.plane_margin_mm;
    KeepTheObjectsStaticParts(frame, static_above, o, &verdict);
  }
  if (plane) KeepTheObjectsBand(frame, height_mm, plane->head<3>(), o, &verdict);
  return verdict;
}

}  // namespace

SupportModel RemoveSupport(std::vector<PointCloud>* frames, const SupportRemovalOptions& options,
                           const std::vector<Eigen::Isometry3d>& platter_from_frame) {
  if (const std::string bad = options.Validate(); !bad.empty()) throw InputError("support removal: " + bad);
  if (!platter_from_frame.empty() && platter_from_frame.size() != frames->size())
    throw InputError("support removal: " + std::to_string(platter_from_frame.size()) + " platter poses for " +
                     std::to_string(frames->size()) + " frames");
  SupportModel model;
  model.static_points.assign(frames->size(), 0);
  model.removed_points.assign(frames->size(), 0);
  model.band_kept_points.assign(frames->size(), 0);
  if (frames->size() < 3) return model;
  const auto masks = SharedMasks(*frames, options.voxel_mm, options.static_share, {});
  std::vector<std::vector<bool>> turning;
  if (!platter_from_frame.empty()) turning = SharedMasks(*frames, options.voxel_mm, options.platter_share, platter_from_frame);

  std::vector<Eigen::Vector3f> static_points;
  Eigen::Vector3d moving_mean = Eigen::Vector3d::Zero();
  std::size_t moving = 0;
  for (std::size_t f = 0; f < frames->size(); ++f)
    for (std::size_t i = 0; i < masks[f].size(); ++i) {
      if (masks[f][i]) {
        ++model.static_points[f];
        if (i % 4 == 0) static_points.push_back((*frames)[f].positions_mm[i]);  // a sample is plenty for a plane
      }
      if (!masks[f][i] || (!turning.empty() && turning[f][i])) {  // what may be the object
        moving_mean += (*frames)[f].positions_mm[i].cast<double>();
        ++moving;
      }
    }
  model.plane = DominantPlane(static_points, options);
  if (model.plane && moving > 0) {
    moving_mean /= double(moving);
    // Turn the normal to the object's side: the mean of what may be the object lies above the support.
    if (model.plane->head<3>().dot(moving_mean) + model.plane->w() < 0) *model.plane = -*model.plane;
  }
  for (std::size_t f = 0; f < frames->size(); ++f) {
    PointCloud& frame = (*frames)[f];
    const FrameVerdict verdict = ClassifyFrame(frame, masks[f], turning.empty() ? nullptr : &turning[f], model.plane, options);
    for (const bool k : verdict.keep) model.removed_points[f] += !k;
    model.band_kept_points[f] = verdict.band_kept;
    frame = Subset(frame, verdict.keep);
  }
  return model;
}

}  // namespace colorscan::core
