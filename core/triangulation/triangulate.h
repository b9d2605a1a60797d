#pragma once
// Triangulation: the camera ray of an image point meets the laser plane of its step.
// The paper's Eq. (3): with M of Eq. (1) and the plane a x + b y + c z + d = 0 of Eq. (2),
//   [u m31 - m11, u m32 - m12, u m33 - m13] [x]   [m14 - u m34]
//   [v m31 - m21, v m32 - m22, v m33 - m23] [y] = [m24 - v m34]
//   [a,           b,           c          ] [z]   [-d         ]
// where (u, v) is the undistorted pixel (the lens distortion is removed first).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {

// The world point (mm) seen at a distorted pixel on the given plane, or nothing when the ray
// is (nearly) parallel to the plane or the point would lie behind the camera.
std::optional<Eigen::Vector3d> TriangulatePixel(const Calibration& calibration, const Eigen::Vector2d& pixel,
                                                const Eigen::Vector4d& plane);

struct TriangulatedSample {
  Eigen::Vector3f x_in_world_mm;
  int sample_index;  // into the line samples given
};

// All samples of one laser picture, on the plane of `step`. Samples without a valid
// intersection are left out; an unknown step gives nothing.
std::vector<TriangulatedSample> TriangulateLine(const Calibration& calibration, int step,
                                                const std::vector<LineSample>& samples,
                                                LineOrientation orientation = LineOrientation::kVertical);

}  // namespace colorscan::core
