#pragma once
// Laser exposure control: an automatic exposure for the laser pictures, and several exposures
// of one step merged for surfaces that are dark in places and shiny in others.
//
// The sensor is linear (DN above black proportional to exposure), so one picture tells the
// exposure that brings the line's peaks to a target: the given percentile of the per-row peak
// (rows with a line only) is scaled to target_peak_dn. A picture with saturated peaks only
// says "less", so the exposure is cut by at least saturated_cut then.
// Merging: per row, the sample of the exposure with the highest quality (quality falls for
// weak lines and is halved for saturated ones, laser_line.h rule 8); ties go to the longer
// exposure (less shot noise). Rows no exposure found stay absent.

#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {

struct LaserExposureOptions {
  double target_peak_dn = 180;     // above black, for the chosen percentile of the peaks (1..254)
  double percentile = 0.9;         // of the per-row peaks (0..1)
  double black_level_dn = 4;       // the camera's black level (0..100)
  double min_line_dn = 8;          // a row counts when its peak rises this far above its median (> 0)
  double saturated_cut = 0.5;      // at most this share of the exposure when peaks saturate (0..1)
  double min_exposure_us = 10, max_exposure_us = 1e6;

  std::string Validate() const;
};

// The exposure for the next laser picture, given one taken at exposure_us. With no line found
// the exposure is doubled (up to the maximum). Throws InputError for invalid options.
double NextLaserExposureUs(const Image8& picture, PixelFormat format, double exposure_us,
                           const LaserExposureOptions& options = {});

// Samples of one step taken at several exposures (each in increasing row order) merged into one
// line, in increasing row order.
std::vector<LineSample> MergeExposures(const std::vector<std::vector<LineSample>>& per_exposure,
                                       const std::vector<double>& exposures_us);

}  // namespace colorscan::core
