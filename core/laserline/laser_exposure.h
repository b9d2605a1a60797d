#pragma once
// Laser exposure control: an automatic exposure for the laser pictures, and several exposures
// of one step merged for surfaces that are dark in places and shiny in others.
//
// The sensor is linear (DN above black proportional to exposure), so one picture tells the
// exposure that brings the line's peaks to a target: the given percentile of the per-row peak
// (rows with a line only) is scaled to target_peak_dn. A picture with saturated peaks only
// says "less", so the exposure is cut by at least saturated_cut then.
// Merging (HDR-like): per row, the sample of the best-exposed picture: of the unsaturated
// samples the one with the highest peak (the most signal against shot and read noise); ties go
// to the longer exposure. Saturated samples are never kept (a clipped top is not the line's
// shape), and rows no exposure found cleanly stay absent.
//
// In a scan (LaserExposurePlan, app/scan/laser_exposure_control.h): kFixed takes every laser
// picture at the camera's exposure; kAuto starts there and sets each step's exposure from the
// previous step's picture, taking a step again when its picture was off by more than
// retake_ratio (bounded to the start exposure / max_factor .. * max_factor); kMulti takes each
// step at the auto exposure times each of multi_factors and merges them.

#include <optional>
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

// The same, or nothing when the picture shows no line (no row rises min_line_dn above its
// median), so a caller may keep its exposure where the laser misses the object.
std::optional<double> LaserExposureForLine(const Image8& picture, PixelFormat format, double exposure_us,
                                           const LaserExposureOptions& options = {});

// Samples of one step taken at several exposures (each in increasing row order) merged into one
// line, in increasing row order.
std::vector<LineSample> MergeExposures(const std::vector<std::vector<LineSample>>& per_exposure,
                                       const std::vector<double>& exposures_us);

enum class ExposureMode { kFixed, kAuto, kMulti };

// "fixed", "auto", "multi"; throws InputError naming the known ones for anything else.
ExposureMode ExposureModeFromName(const std::string& name);

struct LaserExposurePlan {
  ExposureMode mode = ExposureMode::kFixed;
  LaserExposureOptions control;
  std::vector<double> multi_factors = {1, 4};  // kMulti: the exposures of a step / the auto one (> 0)
  double max_factor = 16;    // the auto exposure stays within start / max_factor .. start * max_factor (>= 1)
  double retake_ratio = 2;   // kAuto: a step is taken again when its exposure was off by more (> 1)

  std::string Validate() const;
};

}  // namespace colorscan::core
