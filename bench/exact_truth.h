#pragma once
// A simulated frame against its exact true surface (colorscan-merge-pairs --to-truth): each
// point's signed distance from the surface the simulator rendered (the posed object mesh and
// the support, ray-cast along the point's own camera ray, so no fitted surface or voxel
// centroid stands between the point and the truth), per laser step, and the pose change that
// best fits the frame's object points onto that surface from the true pose: one Gauss-Newton
// step of point-to-plane ICP with exact correspondences, which is where a registration against
// the truth would take the frame (docs/merging.md, "Line-wise offsets").

#include "app/evaluation/ground_truth.h"
#include "core/geometry/point_cloud.h"

namespace colorscan::bench {

struct ExactFrameFigures {
  std::size_t points = 0;           // object points whose ray meets the object
  double mean_um = 0, spread_um = 0;  // signed distance (+: toward the camera)
  double step_spread_um = 0;        // spread of the steps' means (steps of 20 points or more)
  int steps = 0;
  double pull_deg = 0, pull_mm = 0;  // the best-fit pose change: rotation, translation at the object's centre
};

ExactFrameFigures MeasureAgainstExactSurface(const core::PointCloud& frame, const app::GroundTruth& truth, int frame_index);

}  // namespace colorscan::bench
