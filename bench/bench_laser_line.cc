#include <benchmark/benchmark.h>

#include "bench/bench_pictures.h"
#include "core/laserline/laser_line.h"
#include "core/laserline/laser_line_reference.h"

namespace {

using colorscan::core::LaserLineOptions;
using colorscan::core::LineMethod;

// Line extraction on the red sites of a 1280 x 1024 Bayer RG8 laser picture of the rig.
void RunExtraction(benchmark::State& state, const LaserLineOptions& options, bool reference) {
  const auto& set = colorscan::bench::SimulatedLaserPicture();
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto line = reference
                          ? colorscan::core::ExtractLaserLineReference(set.laser, colorscan::core::PixelFormat::kBayerRG8, options)
                          : colorscan::core::ExtractLaserLine(set.laser, colorscan::core::PixelFormat::kBayerRG8, options);
    samples = line.size();
    benchmark::DoNotOptimize(line.data());
  }
  state.counters["rows_found"] = double(samples);
  state.counters["pictures_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(set.laser.pixels.size()));
}

// The default method, the one scans use.
void BM_LaserLineGaussian(benchmark::State& state) { RunExtraction(state, {}, false); }
BENCHMARK(BM_LaserLineGaussian)->Unit(benchmark::kMicrosecond);

// The default method with every row on its own (rule 9's averaging along the line off): what
// that averaging costs, in the same run.
void BM_LaserLineGaussianPerRow(benchmark::State& state) {
  LaserLineOptions options;
  options.along_line_half_px = 0;
  RunExtraction(state, options, false);
}
BENCHMARK(BM_LaserLineGaussianPerRow)->Unit(benchmark::kMicrosecond);

void BM_LaserLineCog(benchmark::State& state) {
  LaserLineOptions options;
  options.method = LineMethod::kCenterOfGravity;
  RunExtraction(state, options, false);
}
BENCHMARK(BM_LaserLineCog)->Unit(benchmark::kMicrosecond);

// Steger's ridge detector (a 2D Hessian around each row's peak).
void BM_LaserLineSteger(benchmark::State& state) {
  LaserLineOptions options;
  options.method = LineMethod::kSteger;
  RunExtraction(state, options, false);
}
BENCHMARK(BM_LaserLineSteger)->Unit(benchmark::kMicrosecond);

// The plain reference implementation of the default method (what the fast path is checked
// against), for scale.
void BM_LaserLineGaussianReference(benchmark::State& state) { RunExtraction(state, {}, true); }
BENCHMARK(BM_LaserLineGaussianReference)->Unit(benchmark::kMicrosecond);

}  // namespace
