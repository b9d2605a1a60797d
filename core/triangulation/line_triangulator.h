#pragma once
// The fast path of triangulation (triangulate.h is the plain reference): the paper's Eq. (3)
// for a whole laser line at once.
//
// Undistortion is the costly part (Newton's method per pixel), and a line sample always lies
// on an integer row, so the constructor undistorts a grid of nodes once per calibration (every
// node_spacing_px columns of every row) and a sample's viewing ray is interpolated linearly
// between its two nodes. The lens distortion changes slowly: over 4 px the interpolation error
// is below 1e-4 px on the default rig (tests assert the points against the reference).
// With the ray r = R^T (x, y, 1) from the camera centre C (world frame), Eq. (3)'s solution is
// the ray-plane intersection X = C + t r, t = -(n.C + d) / (n.r), the same point the 3x3
// system gives, at a few multiplications per point.

#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/laserline/laser_line.h"
#include "core/triangulation/triangulate.h"

namespace colorscan::core {

struct LineTriangulatorOptions {
  int node_spacing_px = 4;  // pixels between undistorted nodes along a searched row (1..64)
  // The samples' orientation (laser_line.h): for horizontal lines the searched lines are the
  // picture's columns, and the nodes run along them.
  LineOrientation orientation = LineOrientation::kVertical;
};

class LineTriangulator {
 public:
  // Throws InputError for an empty camera or invalid options.
  explicit LineTriangulator(const Calibration& calibration, LineTriangulatorOptions options = {});

  // All samples of one laser picture on the plane of `step` (per-step plane, else the
  // rotating-plane model); the same contract as TriangulateLine.
  std::vector<TriangulatedSample> Triangulate(int step, const std::vector<LineSample>& samples) const;
  // The same for one plane (a, b, c, d) given directly.
  std::vector<TriangulatedSample> TriangulateOnPlane(const Eigen::Vector4d& plane,
                                                     const std::vector<LineSample>& samples) const;

 private:
  const Calibration& calibration_;
  int spacing_px_;
  int nodes_per_line_;
  int lines_;                 // searched lines: rows, or columns for horizontal lines
  bool horizontal_;
  std::vector<float> nodes_;  // per searched line, per node: ideal normalized (x, y)
  Eigen::Matrix3d world_from_camera_rotation_;
  Eigen::Vector3d camera_center_in_world_;
};

}  // namespace colorscan::core
