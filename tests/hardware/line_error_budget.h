#pragma once
// Where a `sim` frame's line-centre error comes from (test_line_error_budget.cc): each laser
// picture's centres row by row against the simulator's exact centre of the same step without
// speckle and noise (hardware/sim/line_truth.h), and one frame's surface RMS against the true
// surface, on a rig with some of its effects switched off.

#include <cstddef>
#include <vector>

#include "core/laserline/laser_line.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

struct RowErrorFigures {
  double rms_px = 0;
  std::size_t rows = 0;
  // The correlation of the errors of red-site rows 2 and 4 px apart along the line (rows whose
  // neighbours were found too): how far along the line one speckle grain's error reaches.
  double correlation_2px = 0, correlation_4px = 0;
  // Percentiles of the absolute error, in pixels.
  double p50_px = 0, p90_px = 0, p99_px = 0;
};

// Steps first_step + k * stride of frame 0 of the built-in figurine; seed 1. One figure per
// entry of `options`, each extracted from the same pictures.
std::vector<RowErrorFigures> MeasureRowErrors(const SimRigConfig& rig, const std::vector<core::LaserLineOptions>& options,
                                              int stride);

// Frame 0's surface RMS (mm) with the true calibration, steps [first, first + count) every
// `stride`-th, against the true surface (object and support).
double FrameSurfaceRmsMm(const SimRigConfig& rig, const core::LaserLineOptions& options, int first, int count,
                         int stride, std::size_t* points = nullptr);

}  // namespace colorscan::hw::sim
