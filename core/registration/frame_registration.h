#pragma once
// Registering all frames of a scan into one model frame (issue 5, steps 1-5): support removal,
// per-frame features, initial alignment of every pair (any rotation), ICP refinement, and a
// pose graph over every pair that registered. Frame 0 (or the first registrable frame) defines
// the model frame. A frame that cannot be registered is reported by name, never placed.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/progress.h"
#include "core/geometry/point_cloud.h"
#include "core/registration/color_agreement.h"
#include "core/registration/features.h"
#include "core/registration/global_alignment.h"
#include "core/registration/icp.h"
#include "core/registration/pose_graph.h"
#include "core/registration/support_removal.h"
#include "core/registration/turntable_seed.h"

namespace colorscan::core {

// The frames' current pose estimate while RegisterFrames runs (for a live view).
struct PoseEstimate {
  std::string stage;                                // "initial alignment", "pose graph"
  const std::vector<PointCloud>* objects = nullptr; // the frames without the support; valid during the call only
  std::vector<Eigen::Isometry3d> model_from_frame;  // identity for frames not (yet) placed
  std::vector<bool> placed;
};

struct FrameRegistrationOptions {
  SupportRemovalOptions support;
  bool remove_support = true;
  float feature_voxel_mm = 2.0f;       // features and RANSAC run on this downsampling
  FeatureOptions features;
  GlobalAlignmentOptions global;
  IcpOptions icp;                      // levels' voxel_mm give the frame pyramid
  double min_overlap = 0.2;            // an edge needs this share of the source paired at the fine level ...
  // After the graph is solved, pairs it puts in smaller overlap (down to this share) are refined
  // from its prediction and join it as edges when they meet the other limits: the upright and
  // the flipped frames of a smooth body share only a band around it, and a few low-overlap pairs
  // across that band were all that tied the two halves (docs/merging.md). 0: off. Off by
  // default: with point_to_quadric it helped (pebble 0.127 -> 0.124 deg, vase 0.076 -> 0.064),
  // alone it made pebble seed 1 worse (0.190 -> 0.203 deg).
  double weak_link_min_overlap = 0;
  // ... a point-to-plane RMS below this (right pairs of the simulated rig: under 0.015 mm at
  // full density, under 0.05 mm with every third laser step; docs/merging.md) ...
  double max_edge_rms_mm = 0.06;
  // ... or below this x hypot of the two frames' own depth noise (SelfDepthNoiseMm), where that
  // is larger. With speckle (sim: about 0.05 mm a frame, limit about 0.11 mm) right pairs of the
  // demo fit to 0.066-0.089 mm, wrong ones 0.136 mm and more (docs/merging.md); on sim:ideal
  // (0.005-0.025 mm a frame, the sparser the more) the limit stays max_edge_rms_mm.
  double edge_rms_noise_factor = 1.5;
  double max_edge_color_rms = 0.12;    // ... a luminance RMS below this (0..1) ...
  // ... and at least this share of its overlapping points agreeing in color with one of their
  // nearest partners (NeighbourhoodColorAgreement), else it is no edge: a half turn of a nearly
  // symmetric object fits the geometry as well as the right pose, but puts paint on other paint.
  // Measured against the truth (docs/merging.md): right pairs 0.9965 and more, pebble half
  // turns 0.991 and less.
  double min_edge_color_agreement = 0.994;
  int color_agreement_neighbours = 8;
  // ... relaxed where the frames' own colors change from point to point (sparse points, busy
  // paint): a pair needs 1 - max(1 - min_edge_color_agreement, this x the larger of the two
  // frames' SelfColorDisagreement).
  double color_disagreement_factor = 1.0;
  PoseGraphOptions graph;
  // Edges the pose graph left out as grossly contradicting rivals of equal weight
  // (ResolveGrossConflicts) are tried one at a time: the one whose placement lets at least this
  // many more of the other pairs join as loop closures than any other rival's is kept.
  int min_rival_closure_margin = 2;
  int normal_neighbours = 16;
  std::optional<Eigen::Vector3f> viewpoint_mm;  // the camera centre in the frames' frame, to orient normals
  // Called on the registering thread with each new pose estimate: once the pairs' initial
  // alignments give a spanning tree, and after every step of the pose graph. It should return
  // quickly (a live view keeps the latest and draws it on its own thread).
  std::function<void(const PoseEstimate&)> on_poses;
  // A calibrated turntable's prediction of every frame's pose (turntable_seed.h): pairs start
  // ICP from it, features only where it does not hold.
  std::optional<TurntableSeed> turntable;
  std::string Validate() const;        // empty when valid, else names the bad field
};

struct PairReport {
  int i = 0, j = 0;                    // target, source
  int matches = 0, inliers = 0;
  double fitness = 0, rms_mm = 0, color_rms = 0;
  double color_agreement = 1;          // NeighbourhoodColorAgreement (1 without colors)
  double color_agreement_limit = 0;    // what this pair needed (min_edge_color_agreement, relaxed)
  double rms_limit_mm = 0;             // the ICP RMS it could have (max_edge_rms_mm, relaxed)
  bool accepted = false, kept = false;
  bool seeded = false;                 // ICP started from the turntable's seed, and the seed held
  Eigen::Isometry3d target_from_source = Eigen::Isometry3d::Identity();  // the ICP result
};

struct FrameRegistrationResult {
  std::vector<Eigen::Isometry3d> model_from_frame;  // identity for frames not registered
  std::vector<bool> registered;
  std::vector<double> rms_mm;                       // per frame: its kept edges' ICP RMS (lower is better)
  std::vector<std::size_t> object_points;           // per frame, after support removal
  std::vector<PointCloud> objects;                  // per frame: its points without the support (frame coordinates)
  std::vector<PairReport> pairs;
  SupportModel support;
  PoseGraphResult graph;
  double seconds_support = 0, seconds_features = 0, seconds_pairs = 0, seconds_graph = 0;
  bool cancelled = false;
  std::string message;                              // names frames that did not register
  std::string turntable_warning;                    // seeds given but not holding (turntable_seed.h)
};

// `frames` are in one common frame (the rig's world frame), `names` one per frame for
// messages. Throws InputError for invalid options or fewer than one frame.
FrameRegistrationResult RegisterFrames(const std::vector<PointCloud>& frames, const std::vector<std::string>& names,
                                       const FrameRegistrationOptions& options, Progress& progress);

// The object part of every frame (support removed as in RegisterFrames), for fusion.
std::vector<PointCloud> ObjectPoints(const std::vector<PointCloud>& frames, const FrameRegistrationOptions& options);

}  // namespace colorscan::core
