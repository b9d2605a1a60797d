#pragma once
// Placing by hand a frame the automatic merge could not place (issue 7, item 4): the user picks
// three or more points on the frame and, for each, the same surface point on the placed frames;
// the rigid motion that best maps the one set onto the other (Kabsch, the paper's section 6
// initial transform from matched points) starts ICP against the placed frames (the paper's
// "optimum adjustment", core/registration/icp.h), and the frame then joins the model: it is
// marked registered in registration.json and the model is fused again.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "app/merge/merge_job.h"
#include "core/registration/icp.h"

namespace colorscan::app {

// One pick on each side: a point of the frame being placed (its own, the rig's world,
// coordinates) and the same surface point on the model (model coordinates).
struct PickedPair {
  Eigen::Vector3d frame_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d model_mm = Eigen::Vector3d::Zero();
};

struct ManualAlignmentOptions {
  int min_pairs = 3;
  // Picks whose spread across their main line (the second standard deviation of their
  // positions) is below this lie too near a line to fix the rotation about it.
  double min_spread_mm = 2.0;
  // A pair farther apart than this once the frame is moved by the solve was picked wrongly:
  // a careful click lands within a few point spacings (0.3 mm here) of the point meant, and
  // ICP's coarsest level reaches 6 mm.
  double max_pair_residual_mm = 3.0;
  core::IcpOptions icp;
  // The refined frame must pair at least this share of its points with the model (as an edge
  // of the automatic merge must, FrameRegistrationOptions::min_overlap), else it is no fit.
  double min_fitness = 0.2;
  std::string Validate() const;  // empty when valid, else names the bad field
};

struct PickedPose {
  Eigen::Isometry3d model_from_frame = Eigen::Isometry3d::Identity();
  std::vector<double> residual_mm;  // per pair, |T frame - model| after the solve (lower is better)
  double rms_mm = 0;
};

// Kabsch on the pairs. Throws core::InputError naming what is wrong: fewer than min_pairs
// pairs, picks on a line, or the pairs with a residual above max_pair_residual_mm.
PickedPose SolvePickedPairs(const std::vector<PickedPair>& pairs, const ManualAlignmentOptions& options = {});

// The registered frames of `result` moved into the model frame, as one cloud with normals
// (what the user picks on, and what the frame is refined against).
core::PointCloud PlacedFrames(const MergeResult& result);

struct ManualPlacement {
  PickedPose picked;
  core::IcpResult icp;
  Eigen::Isometry3d model_from_frame = Eigen::Isometry3d::Identity();  // the refined pose
};

// Solves the picks for frame `frame` (an index into result.frame_files) and refines the pose
// with ICP against PlacedFrames(result). Throws core::InputError for a frame that is already
// placed or out of range and for bad picks (SolvePickedPairs), core::RuntimeError when the
// refined frame does not overlap the model (nothing changed either way).
ManualPlacement PlaceFrameByHand(const MergeResult& result, int frame, const std::vector<PickedPair>& pairs,
                                 const ManualAlignmentOptions& options = {});

// The frame joins the model at placement.model_from_frame: it is marked registered (its RMS
// the ICP's), result->registration_path is rewritten, and the registered frames are fused again
// into result->model_path (a mesh is not rebuilt: run the merge's meshing again for one).
void JoinModel(MergeResult* result, int frame, const ManualPlacement& placement,
               const core::CloudFusionOptions& fusion = {});

}  // namespace colorscan::app
