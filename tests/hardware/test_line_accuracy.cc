#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/laserline/laser_exposure.h"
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

// Steger's ridge detector, for the record (docs/BENCHMARKS.md), within the same looser bound.
TEST(LineAccuracy, StegerStaysWithinItsLooserBound) {
  core::LaserLineOptions options;
  options.method = core::LineMethod::kSteger;
  const LineErrors e = MeasureOnIdealRig(options);
  std::printf("Steger: %zu rows, RMS %.4f px, S-curve %.4f px p-p\n", e.rows, e.rms_px, e.phase_bias_peak_to_peak_px);
  EXPECT_GT(e.rows, 1400u);
  EXPECT_LE(e.rms_px, 0.1);
}

// Several exposures of one step merged (laser_exposure.h): the built-in object's dark base and
// blue collar return a red laser at a tenth of its beige, so at the rig's exposure their rows
// are weak or missing; at 4x and 16x they are found, while the bright rows saturate there.
// The merge finds more of the rows with a true line than the rig's exposure alone, keeps no
// saturated sample, and its centres are as accurate as the default method's floor.
TEST(LineAccuracy, MergedExposuresFindMoreRowsAndKeepNoSaturatedSample) {
  static Rig rig = OpenRig("sim:ideal");
  SimWorld& world = *rig.simulation;
  const SimRigConfig& config = world.rig();
  world.SetFilterClosed(true);
  const std::vector<double> exposures_us = {config.camera.exposure_us, 4 * config.camera.exposure_us,
                                            16 * config.camera.exposure_us};
  std::size_t single = 0, single_exact = 0, merged_total = 0, merged_rows = 0, saturated_seen = 0;
  double square_sum = 0;
  for (int step = 40; step < 390; step += 45) {
    world.SetLaserStep(step);
    world.SetLaserOn(true);
    std::vector<std::vector<core::LineSample>> lines;
    for (double e : exposures_us) lines.push_back(core::ExtractLaserLine(world.TakePicture(e), world.pixel_format()));
    world.SetLaserOn(false);
    for (const auto& line : lines)
      for (const core::LineSample& s : line) saturated_seen += s.saturated;
    single += lines[0].size();
    const std::vector<double> exact = ExactLineCentres(world.renderer(), config, step);
    for (const core::LineSample& s : lines[0]) single_exact += !std::isnan(exact[s.row]);
    const std::vector<core::LineSample> merged = core::MergeExposures(lines, exposures_us);
    merged_total += merged.size();
    for (const core::LineSample& s : merged) {
      EXPECT_FALSE(s.saturated) << "step " << step << " row " << s.row;
      if (std::isnan(exact[s.row])) continue;
      square_sum += (s.u_px - exact[s.row]) * (s.u_px - exact[s.row]);
      ++merged_rows;
    }
  }
  const double rms = std::sqrt(square_sum / std::max<std::size_t>(1, merged_rows));
  std::printf("rig exposure: %zu rows (%zu with an exact centre); merged 1x/4x/16x: %zu rows (%zu with an exact centre, "
              "RMS %.4f px); %zu saturated samples refused\n",
              single, single_exact, merged_total, merged_rows, rms, saturated_seen);
  EXPECT_GT(saturated_seen, 0u);  // the long exposures did saturate: the rule was exercised
  EXPECT_GT(merged_rows, single_exact);  // more of the true line found
  EXPECT_LE(rms, 0.05);
}

}  // namespace
}  // namespace colorscan::hw::sim
