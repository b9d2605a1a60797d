#include "ui/viewport/point_picking.h"

#include <algorithm>
#include <limits>

namespace colorscan::ui {
namespace {

// Points this much (relative) behind the front-most candidate still count as the surface in
// front: about 2 mm at the rig's 420 mm. Among them the one nearest the click wins, so a click
// on a flat face picks the point under the cursor, not any point of the face.
constexpr double kSurfaceDepthBand = 0.005;

struct Candidate {
  std::size_t index = 0;
  double eye_depth = 0;  // clip w: the distance along the view direction (perspective)
  double ndc_z = 0;
  double distance_sq_px = 0;
};

}  // namespace

std::optional<std::size_t> PickNearestPoint(const std::vector<Eigen::Vector3f>& points_mm,
                                            const PickQuery& query) {
  const double radius_sq = query.radius_px * query.radius_px;
  std::vector<Candidate> candidates;
  double front_depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points_mm.size(); ++i) {
    const Eigen::Vector3f& p = points_mm[i];
    if (query.clip && !query.clip->contains(p)) continue;
    const Eigen::Vector4d clip = query.clip_from_world * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    if (clip.w() <= 0) continue;  // behind the camera
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    if (ndc.z() < -1.0 || ndc.z() > 1.0) continue;  // outside the near and far planes
    // NDC to pixels: x from the left, y from the top (NDC y points up).
    const double x_px = (ndc.x() + 1.0) * 0.5 * query.width_px;
    const double y_px = (1.0 - ndc.y()) * 0.5 * query.height_px;
    const double dx = x_px - query.click_px.x(), dy = y_px - query.click_px.y();
    const double distance_sq = dx * dx + dy * dy;
    if (distance_sq > radius_sq) continue;
    candidates.push_back({i, clip.w(), ndc.z(), distance_sq});
    front_depth = std::min(front_depth, clip.w());
  }
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (c.eye_depth > front_depth * (1 + kSurfaceDepthBand)) continue;  // a surface behind
    if (best == nullptr || c.distance_sq_px < best->distance_sq_px ||
        (c.distance_sq_px == best->distance_sq_px && c.ndc_z < best->ndc_z)) {
      best = &c;
    }
  }
  if (best == nullptr) return std::nullopt;
  return best->index;
}

namespace {

// Even-odd rule: a ray to the right of `p` crosses the polygon's edges an odd number of times.
bool Inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

std::vector<bool> PointsInsidePolygon(const std::vector<Eigen::Vector3f>& points_mm,
                                      const PickQuery& query,
                                      const std::vector<Eigen::Vector2d>& polygon_px) {
  std::vector<bool> inside(points_mm.size(), false);
  if (polygon_px.size() < 3) return inside;
  for (std::size_t i = 0; i < points_mm.size(); ++i) {
    const Eigen::Vector3f& p = points_mm[i];
    if (query.clip && !query.clip->contains(p)) continue;
    const Eigen::Vector4d clip = query.clip_from_world * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    if (clip.w() <= 0) continue;
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    const Eigen::Vector2d px((ndc.x() + 1.0) * 0.5 * query.width_px, (1.0 - ndc.y()) * 0.5 * query.height_px);
    inside[i] = Inside(polygon_px, px);
  }
  return inside;
}

}  // namespace colorscan::ui
