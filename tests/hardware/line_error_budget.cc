#include "tests/hardware/line_error_budget.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/evaluation/mesh_distance.h"
#include "core/pipeline/frame_pipeline.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/line_truth.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

// Sums for the correlation of pairs (a, b).
struct Pairs {
  double a = 0, b = 0, aa = 0, bb = 0, ab = 0;
  std::size_t n = 0;
  void Add(double x, double y) { a += x, b += y, aa += x * x, bb += y * y, ab += x * y, ++n; }
  double Correlation() const {
    if (n < 2) return 0;
    const double cov = ab / n - (a / n) * (b / n);
    return cov / std::sqrt((aa / n - (a / n) * (a / n)) * (bb / n - (b / n) * (b / n)));
  }
};

// The errors of one picture's centres against the exact ones, added to the sums.
struct ErrorSums {
  double square_sum = 0;
  std::size_t rows = 0;
  Pairs lag2, lag4;
  std::vector<double> absolute;

  void Add(const std::vector<core::LineSample>& samples, const std::vector<double>& exact) {
    std::vector<double> error(exact.size(), std::nan(""));
    for (const core::LineSample& s : samples) {
      if (std::isnan(exact[s.row])) continue;
      error[s.row] = s.u_px - exact[s.row];
      square_sum += error[s.row] * error[s.row];
      absolute.push_back(std::abs(error[s.row]));
      ++rows;
    }
    for (std::size_t v = 0; v + 4 < error.size(); v += 2) {
      if (std::isnan(error[v])) continue;
      if (!std::isnan(error[v + 2])) lag2.Add(error[v], error[v + 2]);
      if (!std::isnan(error[v + 4])) lag4.Add(error[v], error[v + 4]);
    }
  }

  RowErrorFigures Figures() {
    RowErrorFigures f;
    f.rows = rows;
    f.rms_px = std::sqrt(square_sum / std::max<std::size_t>(1, rows));
    f.correlation_2px = lag2.Correlation();
    f.correlation_4px = lag4.Correlation();
    std::sort(absolute.begin(), absolute.end());
    if (!absolute.empty()) {
      const auto at = [&](double q) { return absolute[std::size_t(q * (absolute.size() - 1))]; };
      f.p50_px = at(0.5), f.p90_px = at(0.9), f.p99_px = at(0.99);
    }
    return f;
  }
};

}  // namespace

std::vector<RowErrorFigures> MeasureRowErrors(const SimRigConfig& rig, const std::vector<core::LaserLineOptions>& options,
                                              int stride) {
  SimRigConfig clean = rig;  // the truth: the same step without speckle and noise
  clean.speckle = false;
  clean.camera.noise = false;
  SimWorld world(rig, MakeFigurine(), 1), truth(clean, MakeFigurine(), 1);
  world.PlaceObjectForFrame(0);
  truth.PlaceObjectForFrame(0);
  world.SetFilterClosed(true);
  std::vector<ErrorSums> sums(options.size());
  for (int step = rig.stepper.first_step; step < rig.stepper.first_step + rig.stepper.step_count; step += stride) {
    world.SetLaserStep(step);
    world.SetLaserOn(true);
    const core::Image8 picture = world.TakePicture(rig.camera.exposure_us);
    world.SetLaserOn(false);
    const std::vector<double> exact = ExactLineCentres(truth.renderer(), clean, step);
    for (std::size_t i = 0; i < options.size(); ++i)
      sums[i].Add(core::ExtractLaserLine(picture, world.pixel_format(), options[i]), exact);
  }
  std::vector<RowErrorFigures> figures;
  for (ErrorSums& s : sums) figures.push_back(s.Figures());
  return figures;
}

double FrameSurfaceRmsMm(const SimRigConfig& rig, const core::LaserLineOptions& options, int first, int count,
                         int stride, std::size_t* points) {
  SimWorld world(rig, MakeFigurine(), 1);
  world.PlaceObjectForFrame(0);
  world.SetFilterClosed(true);
  core::FramePipelineOptions pipeline_options;
  pipeline_options.line = options;
  core::FramePipeline pipeline(world.true_calibration(), rig.stepper.first_step, rig.stepper.step_count,
                               pipeline_options);
  for (int step = first; step < first + count; step += stride) {
    world.SetLaserStep(step);
    world.SetLaserOn(true);
    const core::Image8 picture = world.TakePicture(rig.camera.exposure_us);
    world.SetLaserOn(false);
    pipeline.AddLaserPicture(step, picture, world.pixel_format());
  }
  const core::PointCloud cloud = pipeline.frame().ToPointCloud();
  if (points) *points = cloud.size();
  const core::TriangleMesh surface =
      world.support() ? core::MergeMeshes(world.ObjectInWorld(0), *world.support()) : world.ObjectInWorld(0);
  return core::MeasureSurfaceAccuracy(cloud, surface).surface_rms_mm;
}

}  // namespace colorscan::hw::sim
