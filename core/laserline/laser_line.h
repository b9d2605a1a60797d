#pragma once
// Sub-pixel laser line extraction: for every image row, where the laser line crosses it.
// The line runs roughly along the image columns (the laser plane turns about an axis parallel
// to the camera's vertical). This first method is the centre of gravity in a window around
// the peak, on the red sites of a Bayer RG8 mosaic for a red laser (no demosaicing: the green
// and blue sites see a red laser only faintly), or on every pixel of a Mono8 picture.

#include <string>
#include <vector>

#include "core/image/image.h"

namespace colorscan::core {

struct LaserLineOptions {
  // Half-width of the centre-of-gravity window around the peak, in picture pixels (>= 2).
  int window_half_width_px = 5;
  // A row counts only when its peak rises this far above the local background, in DN (> 0).
  double min_peak_dn = 8.0;
  // A second peak outside the window stronger than this share of the first makes the row
  // ambiguous (a reflection, or two surfaces): the row is dropped, not guessed. 0..1.
  double max_second_peak_ratio = 0.5;
  // Values at or above this are saturated (DN, 1..255); rows with more than
  // max_saturated_samples saturated samples are dropped.
  int saturation_dn = 255;
  int max_saturated_samples = 2;
  // Line widths (standard deviation) outside this range are rejected, in picture pixels.
  double min_width_px = 0.3, max_width_px = 6.0;

  // Empty when valid; otherwise what is wrong, naming the field.
  std::string Validate() const;
};

struct LineSample {
  int row = 0;
  float u_px = 0;        // sub-pixel column of the line centre (pixel centres at integers)
  float peak_dn = 0;     // peak above background
  float width_px = 0;    // standard deviation of the profile
  float quality = 0;     // 0..1, higher is better: signal strength and profile shape
};

// One sample per row where a line was found. Throws InputError for invalid options or a
// picture whose format does not fit (Bayer pictures need even sizes).
std::vector<LineSample> ExtractLaserLine(const Image8& picture, PixelFormat format, const LaserLineOptions& options = {});

}  // namespace colorscan::core
