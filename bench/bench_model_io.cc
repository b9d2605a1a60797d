// Model file speed (docs/BENCHMARKS.md): the floor is a 5-million-point binary PLY
// loaded in under a second. The cloud has what a merged colorscan model carries: positions,
// colors and normals (27 bytes a point, 135 MB). The file is written once, to the system's
// temporary folder, and read from the page cache (a second read of a file just saved).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/image/line_region.h"
#include "core/image/png_codec.h"
#include "core/io/ply.h"

namespace {

using colorscan::core::PointCloud;

PointCloud MakeCloud(std::size_t n) {
  PointCloud c;
  c.positions_mm.resize(n);
  c.colors.resize(n);
  c.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float t = float(i) * 1e-4f;
    c.positions_mm[i] = {60 * std::cos(t), 60 * std::sin(t), float(i % 1000) * 0.1f};
    c.colors[i] = {std::uint8_t(i), std::uint8_t(i >> 8), std::uint8_t(i >> 16)};
    c.normals[i] = {std::cos(t), std::sin(t), 0.f};
  }
  return c;
}

std::string BigPlyPath() {
  return (std::filesystem::temp_directory_path() / ("colorscan_bench_5m_" + std::to_string(::getpid()) + ".ply")).string();
}

void BM_WritePly5M(benchmark::State& state) {
  const PointCloud cloud = MakeCloud(5'000'000);
  const std::string path = BigPlyPath();
  for (auto _ : state) colorscan::core::WritePly(path, cloud);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * 5'000'000);
  state.SetBytesProcessed(std::int64_t(state.iterations() * std::filesystem::file_size(path)));
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePly5M)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReadPly5M(benchmark::State& state) {
  const std::string path = BigPlyPath();
  colorscan::core::WritePly(path, MakeCloud(5'000'000));
  for (auto _ : state) {
    const PointCloud cloud = colorscan::core::ReadPly(path);
    benchmark::DoNotOptimize(cloud.positions_mm.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * 5'000'000);
  state.SetBytesProcessed(std::int64_t(state.iterations() * std::filesystem::file_size(path)));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadPly5M)->Unit(benchmark::kMillisecond)->Iterations(5);

// Keeping a laser picture for `reprocess`: cut the region around the line and compress it.
// A synthetic 1280 x 1024 Bayer picture with a slanted Gaussian line on a noisy dark field.
void BM_KeepLaserPicture(benchmark::State& state) {
  colorscan::core::Image8 picture(1280, 1024, 1);
  for (int v = 0; v < picture.height; ++v)
    for (int u = 0; u < picture.width; ++u) {
      const double d = u - (600 + 0.2 * v);
      const int line = (u % 2 == 0 && v % 2 == 0) ? int(200 * std::exp(-d * d / 2)) : int(30 * std::exp(-d * d / 2));
      picture.row(v)[u] = std::uint8_t(std::min(255, 4 + line + int((u * 7 + v * 13) % 3)));
    }
  std::size_t bytes = 0;
  for (auto _ : state) {
    const colorscan::core::LineRegion region = colorscan::core::CutLineRegion(picture);
    bytes = colorscan::core::EncodePng(region.strip).size() + region.start_px.size() * 2;
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["kept_bytes"] = double(bytes);
}
BENCHMARK(BM_KeepLaserPicture)->Unit(benchmark::kMillisecond);

}  // namespace
