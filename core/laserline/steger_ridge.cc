#include "core/laserline/steger_ridge.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace colorscan::core {
namespace {

constexpr int kMaxHalf = 20;              // 3 sigma + the 1.5 sites the centre may move, sigma <= 5
constexpr int kMaxIterations = 6;
constexpr double kMaxOffsetSites = 1.5;
constexpr double kMinNormalAlongRow = 0.17;  // cos 80 degrees
using Taps = std::array<double, 2 * kMaxHalf + 1>;

// The Gaussian g and its derivatives g', g'' at x - i, i = -half..half: sampling the
// derivative of the continuous kernel at a sub-site position gives the derivative of the
// smoothed picture there (Steger's Eq. (1)-(2) family of kernels).
void GaussianTaps(double x, double sigma, int half, Taps& g0, Taps& g1, Taps& g2) {
  const double inv_s2 = 1 / (sigma * sigma), norm = 1 / (std::sqrt(2 * M_PI) * sigma);
  for (int i = -half; i <= half; ++i) {
    const double d = x - i, g = norm * std::exp(-0.5 * d * d * inv_s2);
    g0[i + half] = g;
    g1[i + half] = -d * inv_s2 * g;
    g2[i + half] = (d * d * inv_s2 - 1) * inv_s2 * g;
  }
}

double Dot(const Taps& a, const Taps& b, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

// The picture smoothed along the columns at the searched row (y = 0), per site column around
// the peak: the row's r, r_y, r_yy before the smoothing along the row. Row y stays 0 through
// the iteration (the ridge point is slid back onto it), so this is done once per row.
struct ColumnSums {
  Taps c0{}, c1{}, c2{};
};

// The window: `half` sites each side of the peak, `rows` site rows above and below.
ColumnSums SmoothColumns(const SiteGrid& grid, int j, int peak, float background, double sigma, int half, int rows) {
  Taps g0, g1, g2;
  GaussianTaps(0, sigma, rows, g0, g1, g2);
  ColumnSums sums;
  const int stride = grid.layout.stride_bytes;
  for (int dj = -rows; dj <= rows; ++dj) {
    const std::uint8_t* pixels = grid.picture->row((j + dj) * grid.row_step);
    const double w0 = g0[dj + rows], w1 = g1[dj + rows], w2 = g2[dj + rows];
    for (int di = -half; di <= half; ++di) {
      const double value = double(pixels[std::size_t(peak + di) * stride]) - background;
      sums.c0[di + half] += w0 * value;
      sums.c1[di + half] += w1 * value;
      sums.c2[di + half] += w2 * value;
    }
  }
  return sums;
}

struct Ridge {
  double nx = 1, ny = 0;       // unit normal of the line
  double curvature = 0;        // n^T H n, negative on a bright line
  double along_normal = 0;     // n . grad r
  double value = 0;            // r
};

// Hessian and gradient of the smoothed picture at (x, 0) and the line's normal there, or
// nothing when this is not a bright ridge.
std::optional<Ridge> RidgeAt(const ColumnSums& s, double x, double sigma, int half) {
  Taps g0, g1, g2;
  GaussianTaps(x, sigma, half, g0, g1, g2);
  const int n = 2 * half + 1;
  const double r = Dot(s.c0, g0, n), rx = Dot(s.c0, g1, n), rxx = Dot(s.c0, g2, n);
  const double ry = Dot(s.c1, g0, n), rxy = Dot(s.c1, g1, n), ryy = Dot(s.c2, g0, n);
  // Eigenvalues of the symmetric 2x2 Hessian: mean +- d.
  const double mean = 0.5 * (rxx + ryy), d = std::hypot(0.5 * (rxx - ryy), rxy);
  const double strong = mean - d, weak = mean + d;  // the most negative one first
  if (!(strong < 0) || std::abs(strong) <= std::abs(weak)) return std::nullopt;
  // Its eigenvector, from whichever of the two equivalent forms is better conditioned.
  double nx = rxy, ny = strong - rxx;
  if (std::hypot(strong - ryy, rxy) > std::hypot(nx, ny)) nx = strong - ryy, ny = rxy;
  const double norm = std::hypot(nx, ny);
  if (norm == 0) nx = 1, ny = 0;
  else nx /= norm, ny /= norm;
  if (nx < 0) nx = -nx, ny = -ny;
  return Ridge{nx, ny, strong, rx * nx + ry * ny, r};
}

}  // namespace

std::optional<RidgeFit> StegerRidge(const SiteGrid& grid, int j, int peak, float background_dn, double sigma_sites) {
  const int half = std::min(kMaxHalf, int(std::ceil(3 * sigma_sites + kMaxOffsetSites)));
  const int rows = int(std::ceil(3 * sigma_sites));
  // The whole window inside the region: a window cut at its edge biases a slanted line there.
  if (j - rows < grid.first_row || j + rows > grid.last_row || peak - half < grid.sites.begin ||
      peak + half >= grid.sites.end)
    return std::nullopt;
  const ColumnSums sums = SmoothColumns(grid, j, peak, background_dn, sigma_sites, half, rows);
  double x = 0;
  std::optional<Ridge> ridge;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    ridge = RidgeAt(sums, x, sigma_sites, half);
    if (!ridge || ridge->nx < kMinNormalAlongRow) return std::nullopt;
    // Newton along the normal to the ridge point p = (x, 0) + t n, then along the tangent
    // (-n_y, n_x) back to row 0: the crossing is at x + t / n_x.
    const double t = -ridge->along_normal / ridge->curvature;
    const double step = t / ridge->nx;
    x += step;
    if (std::abs(x) > kMaxOffsetSites) return std::nullopt;
    if (std::abs(step) < 1e-4) break;
  }
  ridge = RidgeAt(sums, x, sigma_sites, half);
  if (!ridge) return std::nullopt;
  // A Gaussian ridge of normal width s smoothed by sigma: r / -r_nn = s^2 + sigma^2 at its top.
  const double normal_variance = ridge->value / -ridge->curvature - sigma_sites * sigma_sites;
  const double normal_sigma = std::sqrt(std::max(0.0, normal_variance));
  return RidgeFit{x, normal_sigma / ridge->nx};
}

}  // namespace colorscan::core
