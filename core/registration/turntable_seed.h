#pragma once
// The merge seeded by a calibrated turntable (issue 5 item 5): where every frame's turntable
// step is known and the calibration has the turntable's axis, each pair of frames starts ICP
// from the relative pose the turntable predicts instead of from a feature match; the feature
// match is the fallback for a pair whose seed does not hold (ICP moves it too far or finds too
// little overlap). Pairs of consecutive frames whose seeds held also give the pose graph a
// prior edge of the turntable's relative pose. A wrong axis shows as seeds that do not hold and
// is reported (FrameRegistrationResult::turntable_warning); the merge then rests on features.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/turntable_axis.h"
#include "core/geometry/point_cloud.h"
#include "core/registration/pose_graph.h"

namespace colorscan::core {

struct TurntableSeed {
  std::vector<Eigen::Isometry3d> model_from_frame;  // per frame, the turntable's prediction (frame 0: identity)
  // A seed holds when ICP from it pairs at least the registration's min_overlap and moves it by
  // at most this much (rotation, and translation at the target frame's centre): the angle
  // error of a drive and the fit's error are far below, a wrong axis is far above.
  double max_correction_deg = 0.5;
  double max_correction_mm = 2.0;
  // The priors' standard deviations (the drive's angle error and the axis fit's). The ICP
  // edges' information counts 1 mm point-to-plane noise over thousands of pairs, which on
  // this rig is about as confident as their measured errors (a few hundredths of a degree);
  // icp_noise_mm rescales the priors against it (1: both taken at face value).
  bool priors = true;
  double prior_rotation_sd_deg = 0.02;
  double prior_translation_sd_mm = 0.02;
  double icp_noise_mm = 1.0;
};

// Seeds from the frames' turntable steps: model_from_frame[f] turns frame f's points back by
// the angle between step f and step 0 (frames are in the world frame, frame 0 is the model's).
TurntableSeed SeedFromTurntable(const TurntableAxis& axis, const std::vector<int>& steps);

// target_from_source of the pair (target i, source j) as the turntable predicts it; none
// without a seed.
std::optional<Eigen::Isometry3d> PairSeed(const std::optional<TurntableSeed>& seed, int i, int j);

// Whether ICP started from `seed_pose` ended within the seed's correction limits.
bool SeedHeld(const Eigen::Isometry3d& seed_pose, const Eigen::Isometry3d& refined, const PointCloud& target,
              const TurntableSeed& seed);

// OptimizePoseGraph, with prior edges of the turntable between the pairs in `held_pairs`
// (consecutive frames whose seed held); `edges` comes back as it went in, with kept flags set.
PoseGraphResult OptimizeWithTurntablePriors(const std::vector<Eigen::Isometry3d>& initial,
                                            std::vector<PoseGraphEdge>* edges, const PoseGraphOptions& options,
                                            const std::optional<TurntableSeed>& seed,
                                            const std::vector<std::pair<int, int>>& held_pairs);

// "" when the seeds held for most consecutive pairs, else a warning naming how many held
// (the axis in the calibration does not match this scan).
std::string TurntableSeedWarning(int frames, const std::vector<std::pair<int, int>>& held_pairs);

}  // namespace colorscan::core
