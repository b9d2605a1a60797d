#pragma once
// OpenCV's ChArUco board of a PlanarTarget (include only from .cc files: it pulls in
// cv::aruco). The board's own geometry (marker corners, corner ids) is used both to render the
// board in the simulator and to detect it, so the two cannot disagree on a layout.

#include <opencv2/aruco/charuco.hpp>

#include "core/calibration/planar_target.h"

namespace colorscan::core {

// Throws InputError naming the dictionary when it is not one of OpenCV's predefined ones.
cv::Ptr<cv::aruco::Dictionary> CharucoDictionary(const std::string& name, const std::string& source_name);
cv::Ptr<cv::aruco::CharucoBoard> MakeCharucoBoard(const PlanarTarget& target);

}  // namespace colorscan::core
