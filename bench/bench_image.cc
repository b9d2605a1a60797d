#include <benchmark/benchmark.h>

#include <cstdint>
#include <numeric>

#include "core/image/image.h"

namespace {

// The memory-read floor: every byte of a 1280 x 1024 8-bit picture summed, in a loop the
// compiler vectorizes (sums of 8-bit values into 64-bit lanes via 32-bit partials per row).
void BM_ImageSum(benchmark::State& state) {
  colorscan::core::Image8 image(1280, 1024, 1);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(i * 2654435761u >> 24);
  for (auto _ : state) {
    std::uint64_t total = 0;
    for (int v = 0; v < image.height; ++v) {
      const std::uint8_t* row = image.row(v);
      std::uint32_t row_sum = 0;  // 1280 * 255 fits easily
      for (int u = 0; u < image.width; ++u) row_sum += row[u];
      total += row_sum;
    }
    benchmark::DoNotOptimize(total);
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(image.pixels.size()));
}
BENCHMARK(BM_ImageSum);

}  // namespace
