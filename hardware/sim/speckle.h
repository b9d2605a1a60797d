#pragma once
// Laser speckle in the simulated camera (the rig file's effects.speckle), and the depth limit
// it sets (ARCHITECTURE.md, "the usual estimate", Dorsch, Hausler and Herrmann 1994):
//   delta_z = lambda / (2 pi sin u sin theta),
// with sin u the observation aperture seen from the object (the lens's entrance pupil radius
// f / 2N over the working distance) and theta the triangulation angle.
//
// The pattern: a rough surface under coherent light gives fully developed speckle, whose
// field in the image is band-limited by the lens's pupil: its spatial frequencies fill a disk
// of radius NA' / lambda, with NA' = 1 / (2 N (1 + M)) the image-side aperture. It is drawn as
// a sum of plane waves with random phases and frequencies uniform in that disk (exponential
// intensity statistics, the pupil's correlation), integrated over each pixel (4 x 4 samples),
// normalized to mean 1, and multiplies the laser light. The object does not move during a
// sweep, so each surface point keeps its speckle as the laser line passes over it; a new pose
// of the object draws a new pattern. Smaller f-numbers: finer grains, more grains per pixel,
// less speckle noise.

#include <cstdint>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

// The speckle's cutoff frequency on the sensor, in cycles per pixel: NA' / lambda.
double SpeckleCutoffCyclesPerPx(const SimRigConfig& rig);

// Per pixel (row-major, width x height) the speckle's intensity factor, mean 1; pixels where
// `wanted` is 0 get 1 (they see no laser light; skipping them saves time).
std::vector<float> SpecklePattern(const SimRigConfig& rig, const std::vector<char>& wanted, std::uint64_t seed);

struct SpeckleLimit {
  double depth_mm = 0;            // lambda / (2 pi sin u sin theta)
  double sin_u = 0;               // observation aperture from the object at look_at
  double triangulation_deg = 0;   // camera-to-laser angle at look_at
};
SpeckleLimit RigSpeckleLimit(const SimRigConfig& rig, const core::Calibration& truth);

// PROJECT/ground_truth/speckle.json: the limit, its inputs, and whether speckle was on.
void WriteSpeckleTruth(const std::string& path, const SimRigConfig& rig, const core::Calibration& truth);

}  // namespace colorscan::hw::sim
