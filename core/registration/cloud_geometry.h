#pragma once
// Geometry of an unorganized colored cloud that registration needs: voxel downsampling,
// normals by PCA over the nearest neighbours, and curvature as surface variation
// (lambda_min / (lambda_0 + lambda_1 + lambda_2) of the neighbourhood covariance, Pauly et al.
// 2002), the "curvature analysis" of the paper's section 6, step 3.

#include <optional>

#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

// One point per occupied voxel of edge voxel_mm: the mean position, color, normal and quality
// of the points inside it. Drops the organized index and faces.
PointCloud VoxelDownsample(const PointCloud& cloud, float voxel_mm);

struct NormalOptions {
  int neighbours = 16;  // points in each PCA neighbourhood (>= 5)
  // Normals are turned to face this point (the camera centre, in the cloud's frame); without
  // it they keep the sign of the cloud's own normals when it has them, else face away from the
  // cloud's centroid.
  std::optional<Eigen::Vector3f> viewpoint_mm;
};

// Fills cloud->normals and cloud->curvature (replacing what was there).
void EstimateNormals(PointCloud* cloud, const NormalOptions& options = {});

// The cloud moved by a rigid transform (positions and normals).
PointCloud Transformed(const PointCloud& cloud, const Eigen::Isometry3d& to_from_cloud);

// The subset of points whose `keep` entry is true (every attribute, no faces).
PointCloud Subset(const PointCloud& cloud, const std::vector<bool>& keep);

// Luminance of an 8-bit sRGB color on 0..1 (Rec. 709 weights on the 8-bit values).
inline float Luminance(const Rgb8& c) { return (0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]) / 255.0f; }

// Chromaticity (r, g) / (r + g + b) of an 8-bit color: a brightness or shading change scales
// the three channels alike and leaves it. Undefined for black (returns (1/3, 1/3)).
inline Eigen::Vector2f Chromaticity(const Rgb8& c) {
  const float sum = float(c[0]) + float(c[1]) + float(c[2]);
  return sum > 0 ? Eigen::Vector2f(float(c[0]) / sum, float(c[1]) / sum) : Eigen::Vector2f(1.0f / 3, 1.0f / 3);
}

}  // namespace colorscan::core
