#pragma once
// Pictures for the benchmarks: real laser pictures of the simulated rig (the default rig,
// built-in object, middle of the sweep), made once per process.

#include "core/calibration/calibration.h"
#include "core/image/image.h"

namespace colorscan::bench {

struct LaserPictureSet {
  core::Image8 laser;         // Bayer RG8, 1280 x 1024
  core::Calibration truth;
  int step = 0;
};

const LaserPictureSet& SimulatedLaserPicture();

}  // namespace colorscan::bench
