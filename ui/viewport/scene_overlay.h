#pragma once
// What the viewport draws over the cloud: the picked points of a measurement (markers joined
// by a line) and the outline of the clipping box. Always drawn whole (not progressive).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

namespace colorscan::ui {

class VtkViewport;

class SceneOverlay {
 public:
  explicit SceneOverlay(VtkViewport* viewport);  // must outlive the overlay
  ~SceneOverlay();
  SceneOverlay(const SceneOverlay&) = delete;
  SceneOverlay& operator=(const SceneOverlay&) = delete;

  // Markers at `points_mm`, consecutive ones joined by a line.
  void SetMarkers(const std::vector<Eigen::Vector3f>& points_mm);
  // Markers at `points_mm`, joined two by two (0 with 1, 2 with 3, ...): picked point pairs.
  void SetMarkerPairs(const std::vector<Eigen::Vector3f>& points_mm);
  void SetBoxOutline(const std::optional<Eigen::AlignedBox3f>& box_mm);

 private:
  void DrawMarkers(const std::vector<Eigen::Vector3f>& points_mm, bool pairs_only);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colorscan::ui
