#pragma once
// Steger's ridge detector (C. Steger, "An unbiased detector of curvilinear structures", IEEE
// PAMI 20(2), 1998), internal to core/laserline: the laser line as the ridge of the picture
// smoothed by a 2D Gaussian of steger_sigma_sites. At a point the Hessian of the smoothed
// picture gives the line's normal n (the eigenvector of its most negative eigenvalue) and the
// Newton step t = -(n . grad r) / (n^T H n) reaches the ridge along n; the ridge point is then
// slid along the line's tangent back onto the row searched, and the step repeated there (the
// kernels are evaluated at sub-site positions, so the one-step bias t^3 / sigma^2 of the
// textbook version at integer sites is iterated away). Curved and slanted lines are followed
// in 2D, not cut row by row, and the smoothing along the line averages noise over rows.

#include <optional>

#include "core/image/image.h"
#include "core/laserline/line_rows.h"

namespace colorscan::core {

// The red (or mono) sites of a picture as a 2D grid: site (i, j) is picture row
// j * row_step, byte i * stride_bytes (a Bayer mosaic's red sites: every other row and column).
struct SiteGrid {
  const Image8* picture = nullptr;
  SiteLayout layout;
  int row_step = 1;
  int first_row = 0, last_row = 0;  // site rows of the region of interest, inclusive
  SiteRange sites;
};

struct RidgeFit {
  double offset_sites = 0;  // where the ridge crosses site row j, from the peak site
  double sigma_sites = 0;   // the line's width along the row (its normal width / |n_x|)
};

// The ridge through the peak site `peak` of site row `j`, whose row background is
// `background_dn`. Nothing when there is no bright ridge there: the Hessian's strongest
// curvature is not negative or not stronger than the other, the line runs within 80 degrees of
// the row (it does not cross the row at one point), or the iteration leaves the peak's site by
// more than 1.5 sites, or the window (3 sigma + 1.5 sites each side, 3 sigma site rows above
// and below) leaves the region: a window cut at the edge would bias a slanted line there.
std::optional<RidgeFit> StegerRidge(const SiteGrid& grid, int j, int peak, float background_dn, double sigma_sites);

}  // namespace colorscan::core
