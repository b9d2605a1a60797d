#pragma once
// Reading a simulated project's ground truth (PROJECT/ground_truth/, docs CLI.md) to measure
// accuracy. Only evaluation code (tests, the demo's report, benchmarks) may use this; no
// processing command reads the ground truth.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/evaluation/mesh_distance.h"
#include "core/geometry/point_cloud.h"

namespace colorscan::app {

struct GroundTruth {
  core::Calibration calibration;
  core::TriangleMesh object;                  // object coordinates
  std::optional<core::TriangleMesh> support;  // world coordinates
  std::vector<Eigen::Isometry3d> world_from_object;
  std::vector<Eigen::Isometry3d> model_from_frame;

  // Everything the camera could see in frame i, in world coordinates: the posed object and
  // the support.
  core::TriangleMesh WorldSurface(int frame_index) const;
};

// Throws core::InputError naming the file and field.
GroundTruth ReadGroundTruth(const std::string& ground_truth_dir);

// A frame's points against the true surface of that frame.
core::SurfaceAccuracy MeasureFrame(const core::PointCloud& frame_points, const GroundTruth& truth, int frame_index);

}  // namespace colorscan::app
