#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/laserline/laser_line.h"
#include "hardware/rig.h"
#include "hardware/sim/line_truth.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

struct LineErrors {
  double rms_px = 0;
  double phase_bias_peak_to_peak_px = 0;  // the pixel-locking S-curve
  std::size_t rows = 0;
};

// Laser pictures of the built-in object on sim:ideal at 8 steps across the sweep, each line
// extracted with `options` and compared row by row with the simulator's exact centres. The
// S-curve: the mean error in 8 bins of the exact centre's phase against the red sites
// (period 2 px), peak to peak.
LineErrors MeasureOnIdealRig(const core::LaserLineOptions& options) {
  static Rig rig = OpenRig("sim:ideal");
  SimWorld& world = *rig.simulation;
  const SimRigConfig& config = world.rig();
  world.SetFilterClosed(true);
  constexpr int kBins = 8;
  double bin_sum[kBins] = {}, square_sum = 0;
  int bin_count[kBins] = {};
  LineErrors result;
  for (int step = 40; step < 390; step += 45) {
    world.SetLaserStep(step);
    world.SetLaserOn(true);
    const core::Image8 picture = world.TakePicture(config.camera.exposure_us);
    world.SetLaserOn(false);
    const std::vector<double> exact = ExactLineCentres(world.renderer(), config, step);
    for (const core::LineSample& s : core::ExtractLaserLine(picture, world.pixel_format(), options)) {
      if (std::isnan(exact[s.row])) continue;
      const double error = s.u_px - exact[s.row];
      square_sum += error * error;
      const int bin = int(std::fmod(exact[s.row], 2.0) / 2.0 * kBins) % kBins;
      bin_sum[bin] += error;
      ++bin_count[bin];
      ++result.rows;
    }
  }
  result.rms_px = std::sqrt(square_sum / std::max<std::size_t>(1, result.rows));
  double lo = 1e9, hi = -1e9;
  for (int b = 0; b < kBins; ++b) {
    if (!bin_count[b]) continue;
    lo = std::min(lo, bin_sum[b] / bin_count[b]);
    hi = std::max(hi, bin_sum[b] / bin_count[b]);
  }
  result.phase_bias_peak_to_peak_px = hi - lo;
  return result;
}

// The floor for the default method (the one scans use): RMS <= 0.05 px against the
// exact centre, S-curve <= 0.02 px peak to peak.
TEST(LineAccuracy, DefaultMethodMeetsTheFloorOnTheIdealRig) {
  const LineErrors e = MeasureOnIdealRig({});
  std::printf("default (Gaussian fit): %zu rows, RMS %.4f px, S-curve %.4f px p-p\n", e.rows, e.rms_px,
              e.phase_bias_peak_to_peak_px);
  EXPECT_GT(e.rows, 1400u);
  EXPECT_LE(e.rms_px, 0.05);
  EXPECT_LE(e.phase_bias_peak_to_peak_px, 0.02);
}

// The centre of gravity, for the record (docs/BENCHMARKS.md): it finds the same rows, but its
// S-curve on the red sites is larger; it must stay within a looser 0.1 px RMS.
TEST(LineAccuracy, CenterOfGravityStaysWithinItsLooserBound) {
  core::LaserLineOptions options;
  options.method = core::LineMethod::kCenterOfGravity;
  const LineErrors e = MeasureOnIdealRig(options);
  std::printf("centre of gravity: %zu rows, RMS %.4f px, S-curve %.4f px p-p\n", e.rows, e.rms_px,
              e.phase_bias_peak_to_peak_px);
  EXPECT_GT(e.rows, 1400u);
  EXPECT_LE(e.rms_px, 0.1);
}

}  // namespace
}  // namespace colorscan::hw::sim
