#pragma once
// The surface's reflectance in the laser's channel, read from the frame's color picture at
// every laser site, so the line extractor can take the paint out of the line's profile
// (laser_line.h, rule 10).
//
// Why: across the line, a laser picture's site sees the laser's Gaussian profile times the
// surface's red reflectance. Where the paint changes across the line, the product's peak moves
// toward the brighter side: a reflectance exp(g x) (g its relative change per pixel) times a
// Gaussian of standard deviation s px is a Gaussian centred s^2 g px off. A laser line that runs
// along a paint border moves as a whole: 75 um off the surface on test_line_albedo.cc's plate,
// and the simulated pebble's frames carried 2-7 um of such offsets per line (docs/merging.md,
// "Line-wise offsets"). The color picture (laser off, filter open, the same view) shows the
// same reflectance times the lamp's light, which changes slowly over the few pixels of a line's
// window, so dividing the laser sites by it leaves the laser's own profile (times the slowly
// varying incidence and distance falloff, which move the centre far less).
//
// The reflectance at the red laser's wavelength is taken as the red of the color picture's
// corrected color (the color response's black, white and matrix, as the points' colors are):
// the camera's red channel alone also sees some of the green (its filters overlap), which
// would under-correct a border between colors of different green (measured: docs/merging.md).
// A Mono8 camera's color picture is grey, not the laser's channel, so it gives no reflectance.

#include <vector>

#include "core/calibration/calibration.h"
#include "core/image/image.h"

namespace colorscan::core {

class LaserAlbedo {
 public:
  LaserAlbedo() = default;  // none: the profiles are fitted as they are
  // `rgb`: the frame's color picture demosaiced (ToRgb, camera values), the size of the laser
  // pictures, which are taken in `format`; `response` the camera's color response; a laser
  // picture's pixel p saw what the color picture shows at p - (shift_u_px, shift_v_px)
  // (Calibration::filter_shift_px), read bilinearly. Throws InputError for a picture that is
  // not 3-channel.
  LaserAlbedo(const Image8& rgb, PixelFormat format, const ColorResponse& response, double shift_u_px = 0,
              double shift_v_px = 0);

  bool empty() const { return values_.empty(); }
  float black_dn() const { return black_dn_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Per pixel of row v: the reflectance at the laser sites, in the red channel's DN above black
  // (white: white_dn - black_dn); 0 where it is not known well enough (darker than kMinDn, or a
  // saturated value among those read) and at pixels that are no laser site (Bayer: not red).
  const float* Row(int v) const { return values_.data() + std::size_t(v) * width_; }
  // Rows and columns swapped (a horizontal line is searched in the transposed picture).
  LaserAlbedo Transposed() const;

  // A darker color site is mostly noise and quantization (8 DN is about 4 % of white).
  static constexpr float kMinDn = 8.0f;
  // Rule 10 divides a row only when no site it reads is more than this much darker than the
  // peak's: dividing scales a dark site's noise and rounding up by the same factor, so a wide
  // line's window reaching into near-black paint would be ruled by its tails. The pebble's
  // stone against its blue spot is 6.7.
  static constexpr float kMaxGain = 8.0f;

 private:
  int width_ = 0, height_ = 0;
  float black_dn_ = 0;
  std::vector<float> values_;
};

}  // namespace colorscan::core
