#pragma once
// Sub-pixel laser line extraction: for every image row, where the laser line crosses it.
// The line runs roughly along the image columns (the laser plane turns about an axis parallel
// to the camera's vertical). Three methods share one set of rules (docs/BENCHMARKS.md has their
// accuracy on the simulated rig):
//   - kGaussianFit (the default, the one scans use): the log-parabola through the peak and its
//     two neighbours, exact for a sampled Gaussian profile, so it has almost no "pixel
//     locking" even when the line is only ~2 px wide;
//   - kCenterOfGravity: the centre of gravity in a window around the peak;
//   - kSteger: Steger's ridge detector (steger_ridge.h): the Hessian of the picture smoothed by
//     a 2D Gaussian of steger_sigma_sites gives the line's normal, and the centre is where the
//     ridge crosses the row, so curved and slanted lines are followed in 2D. It takes rules 1-6
//     and 8 like the others; of rule 7 the width range and min_width_sites (its width is the
//     row's: the normal width / |cos| of the slant), not the Gaussian fit's wide-line rule; and
//     its window must lie inside the region (steger_ridge.h), so the region's first and last
//     3 sigma site rows have no Steger samples.
// A red laser is read on the red sites of a Bayer RG8 mosaic (no demosaicing: the green and
// blue sites see a red laser only faintly), on every pixel of a Mono8 picture, or on the red
// channel of an RGB8 picture.
//
// The rules, per row (the fast path and the plain reference implementation follow them both):
//   1. sites: the red sites of the row inside the region of interest. A Bayer odd row has no
//      red site: it takes the mean of the centres of the rows above and below when both were
//      found and lie within max_row_jump_px of each other, else nothing (the last row, when
//      odd, copies the row above);
//   2. the peak is the first site with the highest value;
//   3. the window is the peak +- window_half_width_px (in sites: the half-width divided by the
//      site spacing, at least 1); it and one more site each side must lie inside the region;
//   4. background = mean of the two sites just outside the window; height = peak - background
//      must reach min_peak_dn;
//   5. a second peak: when the strongest site outside the window and its two background sites
//      rises above background by more than max_second_peak_ratio * height, the row is
//      ambiguous (a reflection, a specular glint or two surfaces) and dropped, not guessed;
//   6. more than max_saturated_samples saturated sites in the window: dropped. kGaussianFit
//      with a saturated site among its three falls back to the centre of gravity (quality
//      halved), since the clipped top is no longer Gaussian;
//   7. the width (standard deviation) must lie in [min_width_px, max_width_px], and be at least
//      min_width_sites site spacings: a narrower line is undersampled (on a Bayer mosaic the
//      red sites are 2 px apart, and a line of sigma 0.7 px leaves its neighbouring sites in
//      the noise), so its centre is not known to sub-pixel precision and it is dropped;
//      kGaussianFit: a line wider than gaussian_max_width_sites is rarely Gaussian on a real
//      surface (grazing light, an albedo or shadow edge across it), so its centre is the
//      centre of gravity over +-3 sigma (the window grows to fit; it must stay in the region);
//   8. quality (0..1) = signal strength (how far the height clears min_peak_dn, full at 4x)
//      times 0.5 when saturated; samples below min_quality are dropped;
//   9. along the line: each centre becomes the value at its row of the least-squares parabola
//      through the site rows found up to along_line_half_px above and below it
//      (line_smoothing.h); each side stops where a centre jumps by more than max_row_jump_px
//      from the one before (never across a depth jump), rows not found are skipped, and with
//      fewer than 4 site rows the row keeps its own centre. Speckle's row-to-row scatter is
//      averaged; done before rule 1 fills in the odd rows;
//  10. with the frame's color picture (laser_albedo.h): the fits of rules 6 and 7 read every
//      site as black + (value - black) * albedo(peak) / albedo(site), the laser's own profile
//      with the paint taken out, so a paint border across the line does not pull its centre
//      toward the brighter side (black: the camera's black level, or the background when that
//      is lower; the ambient light through the filter is reflected by the paint too, so divided
//      it is a flat background the fits take off). Only when every site a fit reads (the window
//      and its two background sites; a wide line's whole +-3 sigma) has a known albedo and none
//      is scaled up more than LaserAlbedo::kMaxGain times; else the row is fitted as it is. The
//      peak, height, second-peak and saturation rules read the picture as it is, and kSteger
//      does not divide (its 2D smoothing reads far beyond the window).

#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/laserline/laser_albedo.h"

namespace colorscan::core {

enum class LineMethod {
  kGaussianFit,      // log-parabola through the peak and its neighbours (default)
  kCenterOfGravity,  // centre of gravity in the window
  kSteger,           // Steger's ridge detector (Hessian of the smoothed picture)
};

// "gaussian", "cog", "steger" (for the command line and rig files); throws InputError naming
// the known ones for anything else.
LineMethod LineMethodFromName(const std::string& name);
const char* LineMethodName(LineMethod method);

// How the laser line runs in the picture (per rig: it depends on how the laser turns).
enum class LineOrientation {
  kVertical,    // along the columns: every row is searched (the default rig)
  kHorizontal,  // along the rows: every column is searched
};

// A rectangle of the picture, in pixels; a width or height of 0 reaches the picture's edge.
struct RegionOfInterest {
  int u0_px = 0, v0_px = 0;
  int width_px = 0, height_px = 0;
};

struct LaserLineOptions {
  LineMethod method = LineMethod::kGaussianFit;
  // kHorizontal: the picture is searched column by column (as if transposed; a Bayer RG8
  // mosaic keeps its red sites at even rows and columns), and each sample's `row` is then the
  // picture column and `u_px` the sub-pixel row.
  LineOrientation orientation = LineOrientation::kVertical;
  // Half-width of the window around the peak, in picture pixels (2..50).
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
  // Rule 7: the narrowest line that is not undersampled, and the widest the Gaussian fit
  // takes, in site spacings (2 px on Bayer, 1 px on mono).
  double min_width_sites = 0.45;
  double gaussian_max_width_sites = 0.75;
  // kSteger: the standard deviation of its 2D smoothing, in site spacings (0.5..5). Its bias
  // over the sub-pixel phase falls as it grows (the sampled line's alias is smoothed away: on
  // Bayer red sites, a sigma 1.2 px line has +-0.04 px at 1, +-0.012 px at 2), while the rows
  // it needs inside the region (3 sigma above and below) and its error on lines that bend and
  // change brightness along their length grow: on the simulated rig 1 is best (BENCHMARKS.md).
  double steger_sigma_sites = 1.0;
  // Bayer odd rows: the two neighbouring centres must agree this well, in pixels (> 0).
  double max_row_jump_px = 2.0;
  // Rule 9: how far along the line each centre is averaged, in picture rows each side
  // (0..16; below 2 site rows, 4 px on Bayer, each row keeps its own centre). 4 px: 5 red-site
  // rows on Bayer; on `sim` a frame's surface RMS falls from 1.21x to about 1.0x the speckle
  // limit, while sim:ideal's line accuracy stays within its floor (docs/accuracy.md).
  int along_line_half_px = 4;
  // Samples whose quality is below this are dropped (0..1).
  double min_quality = 0.0;
  // Only this part of the picture is searched.
  RegionOfInterest roi;

  // Empty when valid; otherwise what is wrong, naming the field.
  std::string Validate() const;
};

struct LineSample {
  int row = 0;           // the row searched (the column, for a horizontal line)
  float u_px = 0;        // sub-pixel column of the line centre (pixel centres at integers; the row, for a horizontal line)
  float peak_dn = 0;     // peak above background
  float width_px = 0;    // standard deviation of the profile
  float quality = 0;     // 0..1, higher is better: signal strength and profile shape
  bool saturated = false;  // a site of the window was saturated (rule 6: kept, quality halved)
};

// One sample per row where a line was found, in increasing row order. Throws InputError for
// invalid options or a picture whose format does not fit (Bayer pictures need even sizes, the
// region of interest must lie inside the picture).
std::vector<LineSample> ExtractLaserLine(const Image8& picture, PixelFormat format, const LaserLineOptions& options = {});

// The same with rule 10: `albedo` is the frame's color picture's reflectance at the laser
// sites (laser_albedo.h; empty: none), the size of the picture. Throws InputError when the
// sizes differ.
std::vector<LineSample> ExtractLaserLine(const Image8& picture, const LaserAlbedo& albedo, PixelFormat format,
                                         const LaserLineOptions& options = {});

// The same after ambient subtraction: `laser_off` is a picture of the same scene and exposure
// with the laser off (same size and format); it is subtracted site by site (clamped at 0), so
// ambient light and fixed patterns do not bias the centre.
std::vector<LineSample> ExtractLaserLine(const Image8& picture, const Image8& laser_off, PixelFormat format,
                                         const LaserLineOptions& options = {});

// The pixel (column, row) a sample stands for, in picture pixels.
inline void SamplePixel(const LineSample& s, LineOrientation orientation, double* u_px, double* v_px) {
  if (orientation == LineOrientation::kVertical) *u_px = s.u_px, *v_px = s.row;
  else *u_px = s.row, *v_px = s.u_px;
}

// laser - laser_off per byte, clamped at 0. Throws InputError when the sizes differ.
Image8 SubtractAmbient(const Image8& laser, const Image8& laser_off);

}  // namespace colorscan::core
