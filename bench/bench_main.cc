#include <benchmark/benchmark.h>

#include "bench/bench_pictures.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::bench {

const LaserPictureSet& SimulatedLaserPicture() {
  static const LaserPictureSet set = [] {
    hw::Rig rig = hw::OpenRig("sim");
    LaserPictureSet s;
    s.truth = rig.simulation->true_calibration();
    s.step = rig.sweep.first_step + rig.sweep.step_count / 2;
    rig.filter->MoveTo(hw::Filter::Position::kClosed);
    rig.laser_stepper->MoveTo(s.step);
    rig.laser->SetOn(true);
    s.laser = rig.camera->Grab(std::chrono::milliseconds(1000)).image;
    rig.laser->SetOn(false);
    return s;
  }();
  return set;
}

}  // namespace colorscan::bench

BENCHMARK_MAIN();
