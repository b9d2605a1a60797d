#pragma once
// How good a merge is, measured against a simulated project's ground truth (evaluation only:
// tests, the demo's report, benchmarks; no processing reads it). Definitions from docs CLI.md,
// "Demo report": pose translation error at the object's centre, surface distances from every
// model point to the true mesh, coverage = share of the true surface seen by some frame that
// lies within 1 mm of the model.

#include <vector>

#include <Eigen/Geometry>

#include "app/evaluation/ground_truth.h"
#include "core/geometry/point_cloud.h"
#include "core/registration/point_tree.h"

namespace colorscan::app {

struct PoseErrors {
  std::vector<double> rotation_deg, translation_mm;  // per frame (lower is better)
  double max_rotation_deg = 0, max_translation_mm = 0;
};

// Errors of estimated model_from_frame against the truth, over the frames marked registered.
PoseErrors MeasurePoseErrors(const std::vector<Eigen::Isometry3d>& model_from_frame, const std::vector<bool>& registered,
                             const GroundTruth& truth);

// The true object in the model frame (frame 0's world coordinates).
core::TriangleMesh ObjectInModel(const GroundTruth& truth);

struct CoverageOptions {
  float seen_mm = 0.5f;     // a true surface sample is seen when a frame point (moved by its true pose) is this close
  float covered_mm = 1.0f;  // and covered when a model point is this close
  float sample_mm = 0.5f;   // spacing of the samples on the true surface
};

// Points spread over every triangle of `mesh` about sample_mm apart, and its vertices.
std::vector<Eigen::Vector3f> SampleMeshSurface(const core::TriangleMesh& mesh, float sample_mm);

// Each frame's points (world coordinates) moved by its true pose into the model frame, one
// nearest-point tree per frame (the frames past the truth's poses are left out).
std::vector<core::PointTree> FrameTreesAtTruePoses(const std::vector<core::PointCloud>& frames, const GroundTruth& truth);

// Coverage (0..1, higher is better) of `model` (model frame) over the object surface the frames
// saw; frames are in their own (world) coordinates.
double MeasureCoverage(const core::PointCloud& model, const std::vector<core::PointCloud>& frames,
                       const GroundTruth& truth, const CoverageOptions& options = {});

}  // namespace colorscan::app
