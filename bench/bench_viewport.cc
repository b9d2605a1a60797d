// colorscan-bench-viewport: how long the 3D viewport blocks the GUI with 5 million colored
// points (issue 7: under 100 ms a redraw while the camera moves, even with software OpenGL).
// Needs an X server with OpenGL: run it under xvfb-run (docs/BENCHMARKS.md has the command).
//
//  BM_PrepareCloud:       making the cloud ready for the view (on a worker thread).
//  BM_CloudViewShowPrepared: showing it then (on the GUI thread).
//  BM_ViewportFullRender: one paint of the whole cloud in one pass (no level of detail).
//  BM_ViewportLodRedraw:  one paint after a camera move: the level of detail (pass 0).
//  BM_ViewportRefine:     from a camera move to the whole cloud drawn, pass by pass. The
//                         counter max_pass_ms is the longest the event loop was held by one
//                         pass (one turn of the loop may run several passes when no input
//                         is waiting; its time is shared among them).

#include <chrono>
#include <cmath>
#include <memory>

#include <QApplication>
#include <QElapsedTimer>

#include <benchmark/benchmark.h>

#include "ui/viewport/cloud_view.h"
#include "ui/viewport/vtk_viewport.h"

namespace {

using colorscan::ui::CloudView;
using colorscan::ui::CloudViewOptions;
using colorscan::ui::StandardView;
using colorscan::ui::VtkViewport;

constexpr std::size_t kPoints = 5'000'000;

// A torus about 120 mm across (an object's size on the rig), colored by its two angles.
colorscan::core::PointCloud Torus(std::size_t n) {
  colorscan::core::PointCloud cloud;
  cloud.positions_mm.reserve(n);
  cloud.colors.reserve(n);
  const std::size_t side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    const double u = 2 * M_PI * static_cast<double>(i % side) / side;
    const double v = 2 * M_PI * static_cast<double>(i / side) / side;
    const double r = 40 + 20 * std::cos(v);
    cloud.positions_mm.emplace_back(static_cast<float>(r * std::cos(u)), static_cast<float>(r * std::sin(u)),
                                    static_cast<float>(20 * std::sin(v)));
    cloud.colors.push_back({static_cast<std::uint8_t>(127 + 127 * std::cos(u)),
                            static_cast<std::uint8_t>(127 + 127 * std::sin(v)), 160});
  }
  return cloud;
}

const colorscan::core::PointCloud& SharedTorus() {
  static const colorscan::core::PointCloud cloud = Torus(kPoints);
  return cloud;
}

struct Scene {
  explicit Scene(std::size_t points_per_pass) : view(&viewport, CloudViewOptions{.points_per_pass = points_per_pass}) {
    viewport.resize(1024, 768);
    viewport.show();
    view.Show(SharedTorus());
    viewport.grabFramebuffer();  // uploads the cloud to the GPU once
    while (!viewport.progressive_complete()) QApplication::processEvents();
  }
  // A camera move (between two standard views), as a drag makes.
  void MoveCamera() {
    front = !front;
    viewport.SetStandardView(front ? StandardView::kFront : StandardView::kIsometric);
  }
  VtkViewport viewport;
  CloudView view;
  bool front = true;
};

// grabFramebuffer() paints and reads the picture back, so the time includes the GPU's work.
void TimePaints(benchmark::State& state, Scene& scene) {
  for (auto _ : state) {
    scene.MoveCamera();
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(scene.viewport.grabFramebuffer());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["points"] = static_cast<double>(kPoints);
  state.counters["passes"] = scene.view.PassCount();
}

void BM_ViewportFullRender(benchmark::State& state) {
  Scene scene(kPoints);
  TimePaints(state, scene);
}

void BM_ViewportLodRedraw(benchmark::State& state) {
  Scene scene(CloudViewOptions{}.points_per_pass);
  TimePaints(state, scene);
}

void BM_ViewportRefine(benchmark::State& state) {
  Scene scene(CloudViewOptions{}.points_per_pass);
  double max_pass_ms = 0;
  for (auto _ : state) {
    scene.MoveCamera();
    const auto start = std::chrono::steady_clock::now();
    scene.viewport.grabFramebuffer();
    while (!scene.viewport.progressive_complete()) {
      const int renders_before = scene.viewport.render_count();
      QElapsedTimer block;
      block.start();
      QApplication::processEvents();
      const int renders = scene.viewport.render_count() - renders_before;
      if (renders > 0) max_pass_ms = std::max(max_pass_ms, block.nsecsElapsed() / 1e6 / renders);
    }
    scene.viewport.grabFramebuffer();  // wait for the last pass to be on screen
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["max_pass_ms"] = max_pass_ms;
  state.counters["passes"] = scene.view.PassCount();
}

// Making a 5 M point cloud ready for the view (copy, random order, VTK arrays): the part the
// main window runs on a worker thread.
void BM_PrepareCloud(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(colorscan::ui::PrepareCloud(SharedTorus(), {}, {}, colorscan::ui::Shading::kColor));
  }
}

// Showing the prepared cloud: what is left on the GUI thread.
void BM_CloudViewShowPrepared(benchmark::State& state) {
  VtkViewport viewport;
  CloudView view(&viewport);
  for (auto _ : state) {
    state.PauseTiming();
    auto prepared = colorscan::ui::PrepareCloud(SharedTorus(), {}, {}, colorscan::ui::Shading::kColor);
    state.ResumeTiming();
    view.Show(std::move(prepared));
  }
}

BENCHMARK(BM_PrepareCloud)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CloudViewShowPrepared)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_ViewportFullRender)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_ViewportLodRedraw)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_ViewportRefine)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  VtkViewport::SetDefaultSurfaceFormat();  // before QApplication
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
