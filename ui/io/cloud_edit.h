#pragma once
// Editing the shown cloud before it is exported: keeping only the points inside a box (crop).
// Every per-point attribute (colors, normals, curvature, quality, organized index, frame)
// follows its point; triangles survive when all three corners do.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"

namespace colorscan::ui {

struct EditedCloud {
  core::PointCloud cloud;
  std::vector<std::uint16_t> frame_of_point;
};

// `frame_of_point` empty or one per point.
EditedCloud CropToBox(const core::PointCloud& cloud,
                      const std::vector<std::uint16_t>& frame_of_point,
                      const Eigen::AlignedBox3f& box_mm);

// Keeps the points whose `keep` is true (one per point).
EditedCloud KeepPoints(const core::PointCloud& cloud, const std::vector<std::uint16_t>& frame_of_point,
                       const std::vector<bool>& keep);

}  // namespace colorscan::ui
