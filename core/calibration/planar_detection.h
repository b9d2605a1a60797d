#pragma once
// Finding a planar board in a picture: chessboard inner corners (OpenCV's detectors, refined to
// sub-pixel by cornerSubPix), ChArUco corners (ArUco markers, then the chessboard corners
// between them, each known by its id), asymmetric circle grids (blob centres ordered into
// OpenCV's grid). A chessboard or circle grid must be seen whole: part of one cannot be told
// apart from a smaller board, so it is refused. A ChArUco board may be partly out of the
// picture, as long as enough corners spread over two directions remain.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/camera_calibration.h"
#include "core/calibration/planar_target.h"
#include "core/image/image.h"

namespace colorscan::core {

struct PlanarDetectionOptions {
  int min_charuco_corners = 12;   // fewer ChArUco corners: refused (>= 6)
  double min_spread = 0.2;        // refused when the points' smaller spread is below this share of the larger, (0, 1)
  std::string Validate() const;
};

struct PlanarDetection {
  bool accepted = false;
  std::string reason;                       // when refused: why, naming the view
  std::vector<int> ids;                     // index into PlanarTarget::Points() per point
  std::vector<Eigen::Vector2d> pixels;      // distorted picture, px
  std::vector<Eigen::Vector3d> x_in_target_mm;
};

// The board in one picture (Bayer RG8, mono or RGB), `view_name` for the reason. Throws
// InputError only for invalid options or an empty picture.
PlanarDetection DetectPlanarTarget(const Image8& picture, PixelFormat format, const PlanarTarget& target,
                                   const std::string& view_name, const PlanarDetectionOptions& options = {});

CalibrationView ToCalibrationView(const std::string& name, const PlanarDetection& detection);

}  // namespace colorscan::core
