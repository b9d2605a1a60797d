#pragma once
// The reprojection RMS a correct camera calibration should report when its points carry only
// noise: a least-squares fit of P parameters to M measurements absorbs P of the noise's M
// degrees of freedom, so its residuals are noise * sqrt(1 - P / M). Issue 3's floor is the
// calibration's RMS within 20 % of this; test_planar_calibration and test_calibration_sim
// both compare with it.

#include <cmath>
#include <cstddef>

namespace colorscan::testing {

// `noise_rms_px`: the points' RMS error from noise (the RMS of the 2D error's length, the
// calibration's own RMS convention); `views` poses (6 parameters each) and the 9 intrinsics
// fx fy cx cy k1 k2 p1 p2 k3 are fitted to the 2 coordinates of `points` points.
inline double NoiseImpliedRmsPx(double noise_rms_px, std::size_t views, std::size_t points) {
  const double parameters = 9 + 6 * double(views);
  return noise_rms_px * std::sqrt(1 - parameters / (2.0 * double(points)));
}

}  // namespace colorscan::testing
