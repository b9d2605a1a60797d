#pragma once
// The simulator's exact laser line centres, the ground truth line extraction is measured
// against: per image row, the centroid of the noise-free laser light on the sensor (the laser
// picture's expected signal minus the laser-off picture's, divided by each site's response to
// the laser's wavelength, so every pixel counts, whatever its Bayer color).
// Only rows where that profile is one clean line have a centre: one peak, the light within
// +-window_px of it, nothing else in the row above 5 % of it.

#include <vector>

#include "hardware/sim/sim_renderer.h"

namespace colorscan::hw::sim {

struct ExactLineOptions {
  int window_px = 10;         // half-width of the centroid window (the line's sigma is ~1-2 px)
  double min_peak_dn = 20;    // weaker lines are left out (DN of a red site)
};

// One entry per image row: the exact centre column, or NaN where the row has no clean line.
std::vector<double> ExactLineCentres(const SimRenderer& renderer, const SimRigConfig& rig, int step,
                                     const ExactLineOptions& options = {});

}  // namespace colorscan::hw::sim
