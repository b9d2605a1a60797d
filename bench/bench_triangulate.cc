#include <benchmark/benchmark.h>

#include "bench/bench_pictures.h"
#include "core/laserline/laser_line.h"
#include "core/triangulation/triangulate.h"

namespace {

// Eq. (3) with undistortion for every sample of one laser picture (about one per row).
void BM_TriangulateLine(benchmark::State& state) {
  const auto& set = colorscan::bench::SimulatedLaserPicture();
  const auto line = colorscan::core::ExtractLaserLine(set.laser, colorscan::core::PixelFormat::kBayerRG8);
  for (auto _ : state) {
    const auto points = colorscan::core::TriangulateLine(set.truth, set.step, line);
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(line.size()));
}
BENCHMARK(BM_TriangulateLine)->Unit(benchmark::kMicrosecond);

}  // namespace
