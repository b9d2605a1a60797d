#pragma once
// Reading and writing CAL.json (docs CLI.md, "Calibration"; format "colorscan-calibration",
// version 1). Unknown extra fields are allowed; a missing or bad required field is an
// InputError naming the file and the field.

#include <string>

#include "core/calibration/calibration.h"

namespace colorscan::core {

Calibration ReadCalibration(const std::string& path);
Calibration ParseCalibration(const std::string& json_text, const std::string& source_name);

std::string CalibrationToJson(const Calibration& calibration);
void WriteCalibration(const std::string& path, const Calibration& calibration);  // atomic

}  // namespace colorscan::core
