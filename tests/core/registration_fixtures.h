#pragma once
// Synthetic views of the simulator's figurine for registration tests: points spread over the
// surface facing a viewpoint (no occlusion test), with the mesh's colors, optionally noisy.

#include <random>

#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"
#include "hardware/sim/builtin_objects.h"

namespace colorscan::testing_support {

inline core::PointCloud ViewOf(const core::TriangleMesh& mesh, const Eigen::Vector3f& view_dir, float spacing_mm,
                               float noise_mm, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(0.0f, noise_mm);
  core::PointCloud cloud;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f a = mesh.vertices_mm[f[0]], b = mesh.vertices_mm[f[1]], c = mesh.vertices_mm[f[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    if (n.dot(view_dir) < 0.2f) continue;
    const float longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int steps = std::max(1, int(std::ceil(longest / spacing_mm)));
    for (int i = 0; i < steps; ++i)
      for (int j = 0; i + j < steps; ++j) {
        const float u = (i + 0.33f) / steps, v = (j + 0.33f) / steps;
        const Eigen::Vector3f p = a + (b - a) * u + (c - a) * v + n * (noise_mm > 0 ? noise(random) : 0.0f);
        cloud.positions_mm.push_back(p);
        core::Rgb8 color{128, 128, 128};
        if (!mesh.colors.empty())
          for (int k = 0; k < 3; ++k)
            color[k] = std::uint8_t((1 - u - v) * mesh.colors[f[0]][k] + u * mesh.colors[f[1]][k] + v * mesh.colors[f[2]][k]);
        cloud.colors.push_back(color);
      }
  }
  return cloud;
}

inline Eigen::Isometry3d Pose(double angle_deg, const Eigen::Vector3d& axis, const Eigen::Vector3d& translation_mm) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle_deg * M_PI / 180, axis.normalized()).toRotationMatrix();
  t.translation() = translation_mm;
  return t;
}

}  // namespace colorscan::testing_support
