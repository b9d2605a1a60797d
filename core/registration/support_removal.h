#pragma once
// What belongs to the object (issue 5, step 1): the support the object rests on, and any other
// static background, stays put while the object moves between frames. Left in, it would pull
// every frame to the same place. It is found from the data alone (no ground truth):
//  1. a point is static when most other frames have a point within about a voxel of it;
//  2. the static points' dominant plane (RANSAC) is the support's top; the object lies on the
//     side of it where most moving points are, so everything on the other side (the plinth's
//     sides, the table) goes too;
//  3. a point within a margin of the plane is support unless it belongs to the object: its
//     normal lies across the plane's or it lies right under the object's points (a wall meeting
//     the support, not the support's own top), and it is connected to the object's points above
//     the margin. (Motion cannot tell there: the support's points lie next to it in the frames
//     where the object stands elsewhere.) Without normals the whole band goes, as before.
// On a turntable (`platter_from_frame` given) the object turns with the platter, so a body of
// revolution about the axis is static in the world like the platter: there a point above the
// band is support only when it is static in the world but does not turn with the platter (a
// fixed background). Optionally, static pieces above the band that touch the object's moving
// points more than the support's are kept as the object's.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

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
  // A point of the band next to the plane stays with the object when its normal is at least this
  // far from the plane's normal (the support's top has the plane's normal; a wall meeting it
  // lies across) and it is within connect_mm of the object's points above the band.
  double band_min_normal_angle_deg = 45;
  float connect_mm = 1.0f;
  // ... or when one of the object's points lies above it within this distance across the
  // plane's normal (a wall going straight down; its foot's normals tilt toward the support's).
  float under_object_mm = 0.25f;
  // Static pieces above the band that touch more of the object's moving points than of the
  // support's are the object's (parts that land where they were in other frames: a vase's rim
  // turned about its own axis). Off by default: kept, such parts pull the frames to the same
  // place as the support would (docs/merging.md: two of five figurine frames did not register).
  bool keep_static_parts_of_object = false;
  // On a turntable: a point turns with the platter when at least this share of the other frames,
  // turned back by the platter, has it (a patch of the object is seen in only a few frames).
  double platter_share = 0.2;
  std::string Validate() const;     // empty when valid, else names the bad field
};

struct SupportModel {
  // The support's top plane n.x + d = 0 with n pointing to the object's side; absent when the
  // static points hold no dominant plane.
  std::optional<Eigen::Vector4d> plane;
  std::vector<std::size_t> static_points;  // per frame
  std::vector<std::size_t> removed_points;  // per frame
  std::vector<std::size_t> band_kept_points;  // per frame: points next to the plane kept as the object's
};

// Removes the support and static background from every frame in place; frames are in one
// common (the rig's world) frame. Needs at least 3 frames to tell static from moving; with
// fewer, nothing is removed. Throws InputError for invalid options.
// `platter_from_frame`: on a calibrated turntable, per frame the pose that turns its points back
// to the platter's position of frame 0 (TurntableSeed::model_from_frame); empty without one.
SupportModel RemoveSupport(std::vector<PointCloud>* frames, const SupportRemovalOptions& options = {},
                           const std::vector<Eigen::Isometry3d>& platter_from_frame = {});

}  // namespace colorscan::core
