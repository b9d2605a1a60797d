#pragma once
// Gloss of the simulated surfaces (issue 5's "dark and shiny" object): a specular lobe over the
// diffuse albedo, in the colour picture under the rig's light and in the laser pictures.
//
// The lobe is the normalized Blinn-Phong one, f_s = k_s (m + 8) / (8 pi) (n.h)^m, with h the unit
// half-vector between the directions to the light and to the camera. The (m + 8) / (8 pi) factor
// keeps the light the lobe reflects at about k_s for any exponent m, and the diffuse part is
// scaled by (1 - k_s), so a surface never returns more than it receives (energy-plausible).
// Relative to a white Lambertian surface (BRDF 1 / pi) under the same irradiance, a glossy
// surface of albedo a returns (1 - k_s) a + k_s (m + 8) / 8 (n.h)^m. The specular light is white
// (a dielectric: lacquer, glaze), and the ground truth's colours stay the diffuse albedo.

#include <Eigen/Core>

#include "core/calibration/calibration.h"

namespace colorscan::hw::sim {

struct Gloss {
  float specular = 0;   // k_s, the share of the light the lobe reflects: 0 matt, ~0.05 a lacquer
  float shininess = 0;  // m, the Blinn-Phong exponent: the lobe's half-width is about sqrt(2 ln 2 / m) rad
};

// k_s (m + 8) / 8 (n.h)^m: the lobe toward the camera relative to a white Lambertian surface,
// per unit of irradiance (the caller applies cos(incidence)). 0 when either direction lies
// behind the surface. All three vectors unit length.
double SpecularRelative(const Gloss& gloss, const Eigen::Vector3d& normal, const Eigen::Vector3d& to_light,
                        const Eigen::Vector3d& to_camera);

// The rig's light for the colour picture: a uniform diffuse surround (a matt surface's radiance is
// its albedo whatever its normal, as the renderer always assumed) of which kLampShare comes from
// a compact lamp kLampAboveCameraMm above the camera (world z). Only the lobe sees the lamp as a
// point; the diffuse part keeps the uniform model, so matt surfaces render exactly as before (an
// approximation: a real lamp would shade matt surfaces by their incidence too).
constexpr double kLampShare = 0.25;
constexpr double kLampAboveCameraMm = 150.0;
Eigen::Vector3d RigLampPosition(const core::Calibration& truth);

// The specular light of a glossy point in the colour picture, relative to a white Lambertian one:
// k_s (1 - kLampShare) from the uniform surround (a normalized lobe under uniform light returns
// k_s) plus kLampShare times the lobe toward the lamp times cos(lamp incidence); `lamp_visible`
// false when the lamp is shadowed.
double AmbientSpecular(const Gloss& gloss, const Eigen::Vector3d& normal, const Eigen::Vector3d& to_lamp,
                       const Eigen::Vector3d& to_camera, bool lamp_visible);

}  // namespace colorscan::hw::sim
