#pragma once
// The initial alignment of two frames with no user (the paper's section 6, steps 3-4; issue 5,
// step 3): mutually matched feature descriptors, RANSAC over three-match samples (with an
// edge-length test that rejects most wrong samples before any transform is solved), Kabsch
// (SVD) on the winning sample's inliers. Any rotation, flips included: nothing assumes the
// frames start near each other.

#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"
#include "core/registration/features.h"
#include "core/registration/point_tree.h"

namespace colorscan::core {

struct GlobalAlignmentOptions {
  float inlier_mm = 4.0f;          // a match is an inlier when it lands within this of its partner
  float edge_ratio = 0.9f;         // sampled triangles must keep edge lengths to this ratio
  int max_iterations = 20000;      // RANSAC samples
  int verified_hypotheses = 8;     // the best samples by inlier count are checked on the whole clouds
  float fitness_mm = 3.0f;         // a source point overlaps the target when this close after the transform
  unsigned seed = 7;               // the RANSAC sampler's seed (the result is deterministic)
};

struct GlobalAlignment {
  Eigen::Isometry3d target_from_source = Eigen::Isometry3d::Identity();
  int matches = 0;        // mutual descriptor matches
  int inliers = 0;        // of those, consistent with the transform (higher is better)
  double fitness = 0;     // share of source points within fitness_mm of the target (0..1, higher is better)
  double color_fitness = 0;  // of all source points, the share that is within it and agrees in color
  bool found = false;
};

GlobalAlignment AlignGlobally(const PointCloud& source, const Features& source_features, const PointCloud& target,
                              const Features& target_features, const PointTree& target_tree,
                              const GlobalAlignmentOptions& options = {});

// Whether two colors of one surface point seen in two frames agree: luminance within 40 % once
// the source's is scaled by `gain` (target over source exposure), chromaticity within 0.04
// (both unchanged by the exposure); two dark colors always agree.
bool ColorsAgree(const Rgb8& source, const Rgb8& target, float gain);

// Like Overlap, counting only the points whose color agrees with their nearest target point's
// (ColorsAgree, one gain for the whole pair); Overlap when either cloud has no colors.
double ColorConsistentOverlap(const PointCloud& source, const PointCloud& target, const PointTree& target_tree,
                              const Eigen::Isometry3d& target_from_source, float distance_mm, int stride = 1);

// The share of `source` points within distance_mm of the tree's points after `target_from_source`
// (every `stride`-th source point).
double Overlap(const PointCloud& source, const PointTree& target_tree, const Eigen::Isometry3d& target_from_source,
               float distance_mm, int stride = 1);

}  // namespace colorscan::core
