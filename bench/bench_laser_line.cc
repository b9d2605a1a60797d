#include <benchmark/benchmark.h>

#include "bench/bench_pictures.h"
#include "core/laserline/laser_line.h"

namespace {

// Centre of gravity on the red sites of a 1280 x 1024 Bayer RG8 laser picture of the rig.
void BM_LaserLineCog(benchmark::State& state) {
  const auto& set = colorscan::bench::SimulatedLaserPicture();
  std::size_t samples = 0;
  for (auto _ : state) {
    const auto line = colorscan::core::ExtractLaserLine(set.laser, colorscan::core::PixelFormat::kBayerRG8);
    samples = line.size();
    benchmark::DoNotOptimize(line.data());
  }
  state.counters["rows_found"] = double(samples);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(set.laser.pixels.size()));
}
BENCHMARK(BM_LaserLineCog)->Unit(benchmark::kMicrosecond);

}  // namespace
