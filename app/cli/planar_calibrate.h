#pragma once
// `colorscan-cli calibrate camera --target chessboard|charuco|circles|BOARD.json`: Zhang's
// method on a planar board, from photographs (--images DIR) or on the simulated rig (--rig).

#include <cstdint>
#include <string>

namespace colorscan::app::cli {

struct PlanarCalibrateArguments {
  std::string rig;     // sim or sim:ideal, or empty
  std::string images;  // a folder of photographs, or empty
  std::string target;
  std::string out;
  int views = 9;       // simulated rigs: board poses (2..16)
  std::uint64_t seed = 1;
};

// Prints the report and writes the camera calibration to `out`. Throws core::InputError for bad
// input (no board found in any photograph, pictures of different sizes, fewer than 2 views).
int RunPlanarCameraCalibration(const PlanarCalibrateArguments& arguments);

}  // namespace colorscan::app::cli
