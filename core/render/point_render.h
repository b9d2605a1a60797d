#pragma once
// A picture of a colored point cloud without any display or OpenGL (for the demo's
// model.png and reports): points splatted into a z-buffer from a camera looking at the cloud's
// centre, lit by a headlight where normals are known, written as PNG.

#include <string>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct PointRenderOptions {
  int width_px = 1024, height_px = 768;
  double azimuth_deg = 45, elevation_deg = 25;  // where the viewer stands, around the cloud
  int splat_px = 2;                             // each point covers splat x splat pixels
  Rgb8 background{40, 44, 52};
};

// Throws RuntimeError when the file cannot be written.
void RenderPointsToPng(const PointCloud& cloud, const std::string& png_path, const PointRenderOptions& options = {});

}  // namespace colorscan::core
