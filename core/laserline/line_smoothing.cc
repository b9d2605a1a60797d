#include "core/laserline/line_smoothing.h"

#include <cmath>

namespace colorscan::core {
namespace {

// The site rows of v's window on one side (direction -1 or +1), as offsets from v in site
// rows, walking away from v: rows not found are skipped, and the walk stops at the first row
// whose centre jumps by more than max_row_jump_px from the last one taken (a depth jump: the
// other surface is left out).
void CollectSide(const std::vector<std::optional<LineSample>>& found, const RowRange& rows, int v, int direction,
                 int max_half, int row_step, const LaserLineOptions& options, std::vector<int>* window) {
  float last = found[v]->u_px;
  for (int j = 1; j <= max_half; ++j) {
    const int r = v + direction * j * row_step;
    if (r < rows.begin || r >= rows.end) return;
    if (!found[r]) continue;
    if (std::abs(found[r]->u_px - last) > options.max_row_jump_px) return;
    last = found[r]->u_px;
    window->push_back(j * direction);
  }
}

double Det3(double a, double b, double c, double d, double e, double f, double g, double h, double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

// The least-squares parabola u = a + b j + c j^2 through the window's centres, at j = 0 (a):
// exact for a line that bends with constant curvature, so only the scatter is averaged. Its
// normal equations solved by Cramer's rule; nothing when they are singular.
std::optional<double> ParabolaAtCentre(const std::vector<std::optional<LineSample>>& found, int v,
                                       const std::vector<int>& window, int row_step) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, t0 = 0, t1 = 0, t2 = 0;
  for (int j : window) {
    const double u = found[v + j * row_step]->u_px, jj = double(j) * j;
    s0 += 1, s1 += j, s2 += jj, s3 += jj * j, s4 += jj * jj;
    t0 += u, t1 += u * j, t2 += u * jj;
  }
  const double det = Det3(s0, s1, s2, s1, s2, s3, s2, s3, s4);
  if (std::abs(det) < 1e-9) return std::nullopt;
  return Det3(t0, s1, s2, t1, s2, s3, t2, s3, s4) / det;
}

}  // namespace

void SmoothAlongLine(std::vector<std::optional<LineSample>>& found, const RowRange& rows, int row_step,
                     const LaserLineOptions& options) {
  const int max_half = options.along_line_half_px / row_step;
  if (max_half < 2) return;  // a parabola through 3 site rows is exact: nothing to average
  // The first row searched: the region's first row of the searched parity.
  const int first = (rows.begin + row_step - 1) / row_step * row_step;
  std::vector<float> smoothed(found.size());
  std::vector<int> window;
  for (int v = first; v < rows.end; v += row_step) {
    if (!found[v]) continue;
    window.assign(1, 0);
    CollectSide(found, rows, v, -1, max_half, row_step, options, &window);
    CollectSide(found, rows, v, +1, max_half, row_step, options, &window);
    std::optional<double> u;
    if (window.size() >= 4) u = ParabolaAtCentre(found, v, window, row_step);  // more rows than unknowns
    smoothed[v] = u ? float(*u) : found[v]->u_px;
  }
  for (int v = first; v < rows.end; v += row_step)
    if (found[v]) found[v]->u_px = smoothed[v];
}

}  // namespace colorscan::core
