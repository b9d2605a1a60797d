#pragma once
// The calibration figures in plain words, for the terminal and the wizards' review pages.

#include <string>

#include "core/calibration/camera_calibration.h"
#include "core/calibration/laser_plane_calibration.h"

namespace colorscan::app {

std::string CameraCalibrationReport(const core::CameraCalibrationResult& result);
std::string LaserCalibrationReport(const core::LaserPlaneCalibrationResult& result);
// The closed filter's image shift and the rotating model's microstep correction, as stored.
std::string FilterShiftReport(const core::Calibration& calibration);

}  // namespace colorscan::app
