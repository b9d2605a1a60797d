#pragma once
// What belongs to the object (issue 5, step 1): the support the object rests on, and any other
// static background, stays put while the object moves between frames. Left in, it would pull
// every frame to the same place. It is found from the data alone (no ground truth):
//  1. a point is static when most other frames have a point within about a voxel of it;
//  2. the static points' dominant plane (RANSAC) is the support's top; the object lies on the
//     side of it where most moving points are, so everything on the other side (the plinth's
//     sides, the table) and within a margin of the plane goes too.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct SupportRemovalOptions {
  // The static test's cell; points within about one cell match. A static surface is sampled by
  // the same laser steps and rows in every frame, so its points repeat to within the noise.
  float voxel_mm = 0.5f;
  double static_share = 0.5;        // a point is static when at least this share of the other frames has it (0..1]
  float plane_margin_mm = 0.5f;     // points closer than this to the support plane (or beyond it) are support
  int ransac_iterations = 300;      // plane hypotheses
  float plane_inlier_mm = 0.3f;     // a static point supports a plane within this distance
  double min_plane_share = 0.3;     // the plane must hold this share of the static points to count
  std::string Validate() const;     // empty when valid, else names the bad field
};

struct SupportModel {
  // The support's top plane n.x + d = 0 with n pointing to the object's side; absent when the
  // static points hold no dominant plane.
  std::optional<Eigen::Vector4d> plane;
  std::vector<std::size_t> static_points;  // per frame
  std::vector<std::size_t> removed_points;  // per frame
};

// Removes the support and static background from every frame in place; frames are in one
// common (the rig's world) frame. Needs at least 3 frames to tell static from moving; with
// fewer, nothing is removed. Throws InputError for invalid options.
SupportModel RemoveSupport(std::vector<PointCloud>* frames, const SupportRemovalOptions& options = {});

}  // namespace colorscan::core
