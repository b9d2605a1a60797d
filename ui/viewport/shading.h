#pragma once
// The drawn color of every point for each Shading of the viewport (no VTK, no Qt).

#include <cstdint>
#include <vector>

#include "core/geometry/point_cloud.h"
#include "ui/viewport/cloud_view.h"

namespace colorscan::ui {

// The color of frame `frame` in Shading::kFrame: 12 well-separated hues, then repeating.
core::Rgb8 FrameColor(int frame);

// One color per point. Falls back to the measured color (grey without colors) when the cloud
// lacks what `shading` needs (normals, curvature, frame ids).
std::vector<core::Rgb8> ShadePoints(const core::PointCloud& cloud,
                                    const std::vector<std::uint16_t>& frame_of_point,
                                    Shading shading);

bool CanShade(const core::PointCloud& cloud, const std::vector<std::uint16_t>& frame_of_point,
              Shading shading);

}  // namespace colorscan::ui
