#pragma once
// Picking a point of a cloud under the mouse, without the renderer: every point is projected
// with the camera's world-to-clip matrix; of those within a radius of the click, the ones on
// the surface nearest the viewer are kept, and of those the one nearest the click wins.
// (VTK's hardware selector takes seconds under llvmpipe; this takes about 10 ms per million
// points and respects the clipping box.)

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace colorscan::ui {

struct PickQuery {
  // World (mm) to OpenGL clip coordinates: NDC x, y, z in [-1, 1] after the divide by w.
  Eigen::Matrix4d clip_from_world = Eigen::Matrix4d::Identity();
  int width_px = 1, height_px = 1;          // the view, in device pixels
  Eigen::Vector2d click_px{0, 0};           // device pixels, origin top left
  double radius_px = 6.0;                   // > 0
  std::optional<Eigen::AlignedBox3f> clip;  // points outside are ignored
};

// Index of the picked point, or nullopt when no point is near enough.
std::optional<std::size_t> PickNearestPoint(const std::vector<Eigen::Vector3f>& points_mm,
                                            const PickQuery& query);

// Which points project inside `polygon_px` (device pixels, origin top left; closed by its last
// vertex joining its first; even-odd rule), in front of the camera and inside query.clip.
// query.click_px and query.radius_px are not used.
std::vector<bool> PointsInsidePolygon(const std::vector<Eigen::Vector3f>& points_mm,
                                      const PickQuery& query,
                                      const std::vector<Eigen::Vector2d>& polygon_px);

}  // namespace colorscan::ui
