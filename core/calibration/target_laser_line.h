#pragma once
// The laser line on the calibration target, for the laser plane calibration. The target is
// flat and evenly coated, so the line's profile across a row is a clean Gaussian; its centre is
// taken from the three samples around the peak by the Gaussian (log-parabola) interpolation,
// which is exact for a sampled Gaussian at any sample spacing. That matters here: on a Bayer
// sensor a red line is seen on every other column only, and where the line is narrow (below
// ~1 px) a centre of gravity over such sparse samples is biased by up to a few tenths of a
// pixel, the same way on every row of a near-vertical line, which no plane fit averages out.

#include <vector>

#include "core/image/image.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {

struct TargetLineOptions {
  double min_peak_dn = 10;             // above the row's background (> 0)
  double max_second_peak_ratio = 0.5;  // a second peak this strong makes the row ambiguous, (0, 1]
  int saturation_dn = 250;             // rows whose peak reaches this are dropped (1..255)
};

// One sample per row where a single, unsaturated line was found (u_px, peak_dn and width_px
// filled in; quality = 1).
std::vector<LineSample> ExtractTargetLaserLine(const Image8& picture, PixelFormat format,
                                               const TargetLineOptions& options = {});

}  // namespace colorscan::core
