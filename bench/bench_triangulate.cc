#include <benchmark/benchmark.h>

#include "bench/bench_pictures.h"
#include "core/laserline/laser_line.h"
#include "core/triangulation/line_triangulator.h"
#include "core/triangulation/triangulate.h"

namespace {

// The plain reference: Newton undistortion and the 3x3 system of Eq. (3) for every sample of
// one laser picture (about one per row).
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

// The fast path the pipeline uses: interpolated undistortion grid, ray-plane form of Eq. (3).
void BM_TriangulateLineFast(benchmark::State& state) {
  const auto& set = colorscan::bench::SimulatedLaserPicture();
  const auto line = colorscan::core::ExtractLaserLine(set.laser, colorscan::core::PixelFormat::kBayerRG8);
  const colorscan::core::LineTriangulator triangulator(set.truth);
  for (auto _ : state) {
    const auto points = triangulator.Triangulate(set.step, line);
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(line.size()));
}
BENCHMARK(BM_TriangulateLineFast)->Unit(benchmark::kMicrosecond);

// What the pipeline pays once per frame to build the undistortion grid (one core when run
// with OMP_NUM_THREADS=1).
void BM_TriangulatorSetup(benchmark::State& state) {
  const auto& set = colorscan::bench::SimulatedLaserPicture();
  for (auto _ : state) {
    const colorscan::core::LineTriangulator triangulator(set.truth);
    benchmark::DoNotOptimize(&triangulator);
  }
}
BENCHMARK(BM_TriangulatorSetup)->Unit(benchmark::kMillisecond);

}  // namespace
