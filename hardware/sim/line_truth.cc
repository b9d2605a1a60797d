#include "hardware/sim/line_truth.h"

#include <cmath>
#include <limits>

namespace colorscan::hw::sim {
namespace {

// The laser light of one row as a red site would see it.
std::vector<double> RowLaserLight(const std::vector<float>& with, const std::vector<float>& without,
                                  const SimRigConfig& rig, int v) {
  const int width = rig.camera.width_px;
  std::vector<double> light(width);
  for (int u = 0; u < width; ++u) {
    int channel = 0;
    if (rig.camera.bayer) channel = v % 2 == 0 ? (u % 2 == 0 ? 0 : 1) : (u % 2 == 0 ? 1 : 2);
    const std::size_t i = std::size_t(v) * width + u;
    light[u] = (with[i] - without[i]) / rig.laser.sensor_response_rgb[channel];
  }
  return light;
}

double CleanCentroid(const std::vector<double>& light, const ExactLineOptions& options) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int width = int(light.size());
  int peak = 0;
  for (int u = 1; u < width; ++u)
    if (light[u] > light[peak]) peak = u;
  const double top = light[peak];
  const int lo = peak - options.window_px, hi = peak + options.window_px;
  if (top < options.min_peak_dn || lo < 0 || hi >= width) return nan;
  if (light[lo] > 0.01 * top || light[hi] > 0.01 * top) return nan;  // the line is wider than the window
  for (int u = 0; u < width; ++u)
    if ((u < lo || u > hi) && light[u] > 0.05 * top) return nan;  // a second line in the row
  double sum = 0, moment = 0;
  for (int u = lo; u <= hi; ++u) {
    sum += light[u];
    moment += light[u] * u;
  }
  return moment / sum;
}

}  // namespace

std::vector<double> ExactLineCentres(const SimRenderer& renderer, const SimRigConfig& rig, int step,
                                     const ExactLineOptions& options) {
  Lighting laser;
  laser.laser_on = true;
  laser.laser_step = step;
  laser.filter_closed = true;
  Lighting dark = laser;
  dark.laser_on = false;
  const std::vector<float> with = renderer.ExpectedSignal(laser), without = renderer.ExpectedSignal(dark);
  std::vector<double> centres(rig.camera.height_px);
  for (int v = 0; v < rig.camera.height_px; ++v) centres[v] = CleanCentroid(RowLaserLight(with, without, rig, v), options);
  return centres;
}

}  // namespace colorscan::hw::sim
