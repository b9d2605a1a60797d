// Where a `sim` frame's line-centre error comes from (docs/accuracy.md, "Where a frame's error
// comes from"): the same laser pictures of frame 0 (every 30th step) with the rig's effects
// switched off one by one, each row against the simulator's exact centre without speckle and
// noise. Errors add as variances, so a cause's share is the root of the difference of squares.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/hardware/line_error_budget.h"

namespace colorscan::hw::sim {
namespace {

SimRigConfig Sim(bool speckle, bool noise, bool bayer) {
  SimRigConfig rig = SimRigByName("sim");
  rig.speckle = speckle;
  rig.camera.noise = noise;
  rig.camera.bayer = bayer;
  return rig;
}

double Share(double with, double without) { return std::sqrt(std::max(0.0, with * with - without * without)); }

void Print(const char* name, const RowErrorFigures& f) {
  std::printf("%-40s rows %5zu  RMS %.4f px  p50 %.3f  p90 %.3f  p99 %.3f  correlation 2 px %.3f, 4 px %.3f\n", name,
              f.rows, f.rms_px, f.p50_px, f.p90_px, f.p99_px, f.correlation_2px, f.correlation_4px);
}

// Speckle is what limits a `sim` frame: its share of the row error is more than 3x the rest
// (pixel noise, the red sites' sampling, slant); the rows' errors are nearly independent 2 px
// apart (what rule 9's averaging along the line relies on), and that averaging lowers the
// error under speckle; the red sites 2 px apart cost accuracy against every pixel (mono).
TEST(LineErrorBudget, SpeckleIsWhatLimitsASimFrame) {
  constexpr int kStride = 30;
  core::LaserLineOptions per_row;
  per_row.along_line_half_px = 0;
  const std::vector<RowErrorFigures> sim = MeasureRowErrors(Sim(true, true, true), {per_row, {}}, kStride);
  const RowErrorFigures& all = sim[0];
  const RowErrorFigures& averaged = sim[1];  // rule 9 on: the default
  const RowErrorFigures no_speckle = MeasureRowErrors(Sim(false, true, true), {per_row}, kStride)[0];
  const RowErrorFigures clean = MeasureRowErrors(Sim(false, false, true), {per_row}, kStride)[0];
  const RowErrorFigures mono = MeasureRowErrors(Sim(false, false, false), {per_row}, kStride)[0];
  Print("sim, every row on its own", all);
  Print("speckle off", no_speckle);
  Print("speckle and noise off", clean);
  Print("speckle and noise off, mono (every pixel)", mono);
  Print("sim, averaged along the line (default)", averaged);
  const double speckle = Share(all.rms_px, no_speckle.rms_px), noise = Share(no_speckle.rms_px, clean.rms_px);
  const double sampling = Share(clean.rms_px, mono.rms_px);
  std::printf("shares (px RMS): speckle %.4f, pixel noise %.4f, red-site sampling %.4f, slant and profile %.4f\n",
              speckle, noise, sampling, mono.rms_px);
  EXPECT_GT(speckle, 3 * no_speckle.rms_px);
  EXPECT_GT(noise, 0.01);      // the noise is on and visible
  EXPECT_GT(clean.rms_px, mono.rms_px);  // sampling on the red sites only costs accuracy
  EXPECT_LT(std::abs(all.correlation_2px), 0.2);
  EXPECT_LT(averaged.rms_px, 0.95 * all.rms_px);
  EXPECT_GT(all.rows, 1000u);
}

}  // namespace
}  // namespace colorscan::hw::sim
