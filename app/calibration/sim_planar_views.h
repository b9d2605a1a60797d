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

// One way to hold the board, as a plan states it.
struct PlanarPose {
  double tilt_axis_deg = 0, tilt_deg = 0;  // turned by tilt_deg about an in-plane axis at tilt_axis_deg from x
  double turn_deg = 0;                     // then turned in its plane
  double shift_x = 0, shift_y = 0;         // direction of the board's centre, as a share of the picture from its middle
};

// The board held at each pose, as close to the camera as keeps it wholly in view (plans other
// than SimPlanarPlacements' are compared with it in test_planar_calibration).
std::vector<Eigen::Isometry3d> PlanarPlacements(const core::PlanarTarget& target, const core::Calibration& truth,
                                                const std::vector<PlanarPose>& poses);

struct SimPlanarCalibration {
  std::vector<core::CalibrationView> views;
  core::CameraCalibrationResult result;
};

// Renders, detects and calibrates; `seed` varies the noise. Throws core::RuntimeError naming
// the view when a detection is refused.
SimPlanarCalibration CalibratePlanarOnSim(const hw::sim::SimRigConfig& rig, const core::Calibration& truth,
                                          const core::PlanarTarget& target, int count, std::uint64_t seed);

}  // namespace colorscan::app
