#pragma once
// Camera calibration on a planar board on the simulated rig: the simulator stands in for the
// engineer's hands and holds the board at `count` poses that together cover the picture
// (tilted by 40 to 60 degrees about various axes, turned in its plane, in the middle, at the edges
// and in the corners), each wholly in view; every picture is detected and Zhang's method
// calibrates from them.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/calibration/camera_calibration.h"
#include "core/calibration/planar_detection.h"
#include "core/calibration/planar_target.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::app {

// `count` (2..24) board poses in the world, the first facing the camera squarely.
std::vector<Eigen::Isometry3d> SimPlanarPlacements(const core::PlanarTarget& target, const core::Calibration& truth,
                                                   int count);

struct SimPlanarCalibration {
  std::vector<core::CalibrationView> views;
  core::CameraCalibrationResult result;
};

// Renders, detects and calibrates; `seed` varies the noise. Throws core::RuntimeError naming
// the view when a detection is refused.
SimPlanarCalibration CalibratePlanarOnSim(const hw::sim::SimRigConfig& rig, const core::Calibration& truth,
                                          const core::PlanarTarget& target, int count, std::uint64_t seed);

}  // namespace colorscan::app
