#include "hardware/sim/sim_color_response.h"

#include <Eigen/LU>

namespace colorscan::hw::sim {
namespace {

Eigen::Matrix3d Crosstalk(const SimCameraConfig& camera) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(camera.color_crosstalk.data());
}

Eigen::Vector3d Light(const SimCameraConfig& camera) {
  return {camera.illuminant_rgb[0], camera.illuminant_rgb[1], camera.illuminant_rgb[2]};
}

}  // namespace

Eigen::Matrix3d CameraFromScene(const SimCameraConfig& camera) {
  const Eigen::Matrix3d c_l = Crosstalk(camera) * Light(camera).asDiagonal();
  const Eigen::Vector3d white_response = c_l * Eigen::Vector3d::Ones();
  Eigen::Vector3d gain;
  for (int k = 0; k < 3; ++k) gain[k] = (camera.color_white_dn[k] - camera.black_level_dn) / white_response[k];
  return gain.asDiagonal() * c_l;
}

Eigen::Matrix3d TrueColorMatrix(const SimCameraConfig& camera) {
  const Eigen::Matrix3d c = Crosstalk(camera);
  const Eigen::Vector3d light = Light(camera);
  const Eigen::Vector3d white_response = c * light;
  return light.cwiseInverse().asDiagonal() * c.inverse() * white_response.asDiagonal();
}

}  // namespace colorscan::hw::sim
