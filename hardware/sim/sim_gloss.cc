#include "hardware/sim/sim_gloss.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace colorscan::hw::sim {

double SpecularRelative(const Gloss& gloss, const Eigen::Vector3d& normal, const Eigen::Vector3d& to_light,
                        const Eigen::Vector3d& to_camera) {
  if (gloss.specular <= 0 || normal.dot(to_light) <= 0 || normal.dot(to_camera) <= 0) return 0;
  const Eigen::Vector3d half = (to_light + to_camera).normalized();
  const double n_dot_h = std::max(0.0, normal.dot(half));
  return gloss.specular * (gloss.shininess + 8.0) / 8.0 * std::pow(n_dot_h, double(gloss.shininess));
}

Eigen::Vector3d RigLampPosition(const core::Calibration& truth) {
  const Eigen::Vector3d camera_center = truth.camera_from_world.inverse().translation();
  return camera_center + kLampAboveCameraMm * Eigen::Vector3d::UnitZ();
}

double AmbientSpecular(const Gloss& gloss, const Eigen::Vector3d& normal, const Eigen::Vector3d& to_lamp,
                       const Eigen::Vector3d& to_camera, bool lamp_visible) {
  if (gloss.specular <= 0) return 0;
  const double surround = gloss.specular * (1 - kLampShare);
  if (!lamp_visible) return surround;
  const double cos_lamp = std::max(0.0, normal.dot(to_lamp));
  return surround + kLampShare * SpecularRelative(gloss, normal, to_lamp, to_camera) * cos_lamp;
}

}  // namespace colorscan::hw::sim
