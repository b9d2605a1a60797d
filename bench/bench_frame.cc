#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "core/pipeline/frame_pipeline.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace {

// A whole sweep of the default rig: the color picture and all 390 laser pictures of frame 0
// (about 510 MB), rendered once per process.
struct Sweep {
  colorscan::core::Calibration truth;
  colorscan::core::PixelFormat format = colorscan::core::PixelFormat::kBayerRG8;
  colorscan::core::Image8 color;
  std::vector<colorscan::core::Image8> laser;
  int first_step = 0;
};

const Sweep& DefaultSweep() {
  static const Sweep sweep = [] {
    colorscan::hw::Rig rig = colorscan::hw::OpenRig("sim");
    Sweep s;
    s.truth = rig.simulation->true_calibration();
    s.first_step = rig.sweep.first_step;
    const auto timeout = std::chrono::milliseconds(5000);
    rig.laser->SetOn(false);
    rig.filter->MoveTo(colorscan::hw::Filter::Position::kOpen);
    const auto color = rig.camera->Grab(timeout);
    s.color = color.image;
    s.format = color.format;
    rig.filter->MoveTo(colorscan::hw::Filter::Position::kClosed);
    for (int i = 0; i < rig.sweep.step_count; ++i) {
      rig.laser_stepper->MoveTo(s.first_step + i);
      rig.laser->SetOn(true);
      s.laser.push_back(rig.camera->Grab(timeout).image);
      rig.laser->SetOn(false);
    }
    return s;
  }();
  return sweep;
}

// Everything the scan does with one frame's pictures: the pipeline (undistortion grid), the
// color picture (demosaic), every laser picture (extraction, triangulation, color), and the
// frame geometry (outliers, normals, curvature, mesh) into the frame's point cloud.
void BM_WholeFrame(benchmark::State& state) {
  const Sweep& sweep = DefaultSweep();
  std::size_t points = 0, faces = 0;
  for (auto _ : state) {
    colorscan::core::FramePipeline pipeline(sweep.truth, sweep.first_step, int(sweep.laser.size()));
    pipeline.SetColorPicture(sweep.color, sweep.format);
    for (std::size_t i = 0; i < sweep.laser.size(); ++i)
      pipeline.AddLaserPicture(sweep.first_step + int(i), sweep.laser[i], sweep.format);
    const colorscan::core::PointCloud cloud = pipeline.frame().ToPointCloud();
    points = cloud.size();
    faces = cloud.faces.size();
    benchmark::DoNotOptimize(cloud.positions_mm.data());
  }
  state.counters["pictures"] = double(sweep.laser.size());
  state.counters["points"] = double(points);
  state.counters["faces"] = double(faces);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(sweep.laser.size()));  // pictures/s
}
BENCHMARK(BM_WholeFrame)->Unit(benchmark::kMillisecond)->Iterations(3);

// Only the frame geometry of a full frame (the last step above).
void BM_FrameGeometry(benchmark::State& state) {
  const Sweep& sweep = DefaultSweep();
  colorscan::core::FramePipeline pipeline(sweep.truth, sweep.first_step, int(sweep.laser.size()));
  for (std::size_t i = 0; i < sweep.laser.size(); ++i)
    pipeline.AddLaserPicture(sweep.first_step + int(i), sweep.laser[i], sweep.format);
  for (auto _ : state) {
    const colorscan::core::PointCloud cloud = pipeline.frame().ToPointCloud();
    benchmark::DoNotOptimize(cloud.positions_mm.data());
  }
}
BENCHMARK(BM_FrameGeometry)->Unit(benchmark::kMillisecond);

}  // namespace
