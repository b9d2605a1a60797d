#pragma once
// Colored point clouds and triangle meshes: the data every stage of colorscan hands on.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

using Rgb8 = std::array<std::uint8_t, 3>;  // 8-bit sRGB

// A colored point cloud, in mm. Optional per-point attributes are either empty or have one
// entry per point; `has_*()` tells which. A frame of a scan also carries its organized index
// (laser step, image row) and the extraction quality of each point.
struct PointCloud {
  std::vector<Eigen::Vector3f> positions_mm;
  std::vector<Rgb8> colors;
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> curvature;
  std::vector<float> quality;  // 0..1, higher is better
  std::vector<std::int32_t> step;
  std::vector<std::int32_t> row;
  // Triangles (indices into positions_mm), counter-clockwise seen from outside.
  std::vector<std::array<std::int32_t, 3>> faces;

  std::size_t size() const { return positions_mm.size(); }
  bool empty() const { return positions_mm.empty(); }
  bool has_colors() const { return !colors.empty(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_curvature() const { return !curvature.empty(); }
  bool has_quality() const { return !quality.empty(); }
  bool has_organized_index() const { return !step.empty() && !row.empty(); }
  bool has_faces() const { return !faces.empty(); }
};

// A triangle mesh with optional per-vertex colors, in mm. Used for the simulator's objects
// and for meshes read from files.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices_mm;
  std::vector<Rgb8> colors;  // empty, or one per vertex
  std::vector<std::array<std::int32_t, 3>> faces;
};

}  // namespace colorscan::core
