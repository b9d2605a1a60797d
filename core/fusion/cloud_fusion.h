#pragma once
// Fusion of registered frames into one colored point cloud (issue 5, step 6): the frames'
// points, moved into the model frame, are averaged per voxel (where frames overlap, their
// noise averages too), then each voxel's point is moved onto a robust plane fitted over all
// frames' points around it (surface_projection.h: a cell fed by one frame keeps that frame's
// whole speckle error, docs/merging.md "Speckle"). Colors are blended across the frames that
// saw a voxel with weights by viewing angle (cos^2 of the angle between the surface normal and
// the direction to that frame's camera) and by line quality, after each frame's exposure is compensated: per-frame,
// per-channel gains solved in the log domain so that overlapping frames agree, frame 0 fixed.
// That leaves no seam where one frame's contribution ends.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/fusion/surface_projection.h"
#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct CloudFusionOptions {
  float voxel_mm = 0.3f;         // one output point per occupied voxel of this edge
  int normal_neighbours = 16;    // PCA neighbourhood for the fused cloud's normals
  bool compensate_exposure = true;
  int gain_iterations = 20;      // alternations of the gain solve
  // Each fused point moved onto the robust local surface of all frames' points around it
  // (surface_projection.h): what brings the model below a single frame's speckle noise.
  bool project_onto_surface = true;
  SurfaceProjectionOptions surface;
  std::string Validate() const;  // empty when valid, else names the bad field
};

struct FusionFrame {
  const PointCloud* points = nullptr;              // in the frame's own (world) coordinates
  Eigen::Isometry3d model_from_frame = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Vector3d> camera_centre_mm; // in the frame's coordinates; weights by viewing angle when known
};

struct CloudFusionResult {
  PointCloud cloud;                  // model frame: positions, colors, normals, curvature
  std::vector<Eigen::Vector3d> gains;  // per frame, per channel (frame 0: 1, 1, 1)
  std::size_t input_points = 0;
  std::vector<std::uint16_t> frames_per_point;  // per output point: how many frames fed it
};

CloudFusionResult FuseClouds(const std::vector<FusionFrame>& frames, const CloudFusionOptions& options = {});

}  // namespace colorscan::core
