#pragma once
// Measures the image shift of the closed laser filter's glass (a tilted plate shifts the whole
// picture sideways by a fraction of a pixel to a few pixels): the target's pits in a picture
// with the filter open and in one with it closed (laser off, exposure raised so the dimmed
// ambient light shows the pits as well), matched pit by pit; the shift is their mean
// displacement. Laser pictures are taken through the closed filter, so triangulation undoes
// this shift (core::Calibration::filter_shift_px).

#include <chrono>
#include <string>

#include <Eigen/Core>

#include "core/calibration/pit_detection.h"
#include "core/calibration/two_plane_target.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct FilterShiftOptions {
  core::PitDetectionOptions detection;
  int min_pits = 10;             // pits found in both pictures (>= 3)
  double max_exposure_gain = 1000;  // the closed picture's exposure at most this times the open one's (>= 1)
  std::chrono::milliseconds grab_timeout{2000};
};

struct FilterShiftMeasurement {
  Eigen::Vector2d shift_px = Eigen::Vector2d::Zero();  // closed minus open, mean over the pits
  Eigen::Vector2d standard_error_px = Eigen::Vector2d::Zero();  // of the mean
  int pits = 0;
  double exposure_gain = 1;  // the closed picture's exposure over the open one's
};

// `open` is the detection in the filter-open target picture just taken (its target still in
// place). Leaves the laser off, the filter open and the exposure as it was. Throws
// core::RuntimeError naming the reason when the closed picture's pits cannot be matched.
FilterShiftMeasurement MeasureFilterShift(hw::Rig& rig, const core::TwoPlaneTarget& target,
                                          const hw::Picture& open_picture, const core::PitDetection& open,
                                          const FilterShiftOptions& options = {});

}  // namespace colorscan::app
