#pragma once
// The camera part of a calibration as OpenCV FileStorage YAML, the file OpenCV's calibration
// sample writes and cv::FileStorage reads:
//   %YAML:1.0 / image_width / image_height / camera_matrix (!!opencv-matrix 3x3) /
//   distortion_coefficients (!!opencv-matrix 5x1: k1 k2 p1 p2 k3) / avg_reprojection_error
// Written and read by our own code (a small subset of YAML, the one FileStorage uses); other
// keys are ignored on reading. Errors are InputErrors naming the file and the field.

#include <string>

#include "core/camera/camera_model.h"

namespace colorscan::core {

std::string CameraToOpenCvYaml(const CameraIntrinsics& camera, double rms_px);
void WriteOpenCvYaml(const std::string& path, const CameraIntrinsics& camera, double rms_px);  // atomic

// Reads image_width, image_height, camera_matrix and distortion_coefficients (4 or 5
// coefficients; more are accepted only when the extra ones are 0). `rms_px` receives
// avg_reprojection_error when present, else 0.
CameraIntrinsics ParseOpenCvYaml(const std::string& text, const std::string& source_name, double* rms_px = nullptr);
CameraIntrinsics ReadOpenCvYaml(const std::string& path, double* rms_px = nullptr);

}  // namespace colorscan::core
