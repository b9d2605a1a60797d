#pragma once
// The simulated camera's color response (resources/rigs/sim-default.json: camera.illuminant_rgb,
// camera.color_crosstalk, camera.color_white_dn): a surface of linear albedo a gives, above the
// black level, S a DN with S = diag(k) C diag(L) (L the light, C the sensor's crosstalk, k the
// channel gains that make a white surface read color_white_dn). A real camera's color filters
// overlap and its light is not white; the white balance undoes k and L for neutrals only, the
// color chart's matrix undoes the rest.

#include <Eigen/Core>

#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

// S: camera DN above black from linear scene RGB.
Eigen::Matrix3d CameraFromScene(const SimCameraConfig& camera);
// The exact correction after the white balance: linear sRGB = M (white-balanced camera values),
// M = diag(L)^-1 C^-1 diag(C L); its rows sum to 1.
Eigen::Matrix3d TrueColorMatrix(const SimCameraConfig& camera);

}  // namespace colorscan::hw::sim
