#pragma once
// White balance and a 3x3 color-correction matrix fitted on a color chart's patches, and the
// response applied to camera values. The fit is least squares in linear light over all the
// patches measured, under the condition that the chart's white patch comes out exactly at its
// reference (so white stays neutral); the matrix is then split into the white balance (the
// camera value that becomes linear white) and a matrix whose rows sum to 1.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"
#include "core/calibration/color_chart.h"

namespace colorscan::core {

struct ColorFitOptions {
  int min_patches = 12;          // measured patches needed for a fit, the white among them
  double max_neutral_chroma = 6; // 8-bit sRGB: a patch whose channels differ less is neutral
};

struct PatchError {
  std::string name;
  Eigen::Vector3d corrected_srgb = Eigen::Vector3d::Zero();  // 8-bit scale
  Eigen::Vector3d reference_srgb = Eigen::Vector3d::Zero();
  double rms = 0;  // over the three channels
};

struct ColorFitResult {
  ColorResponse response;
  std::vector<PatchError> patches;   // the patches measured, chart order
  double rms = 0;                    // over all measured patches and channels, 8-bit sRGB
  double rms_white_balance_only = 0; // the same with the identity matrix
};

// `camera_dn[i]` is the mean camera value of patch i (chart order; NaN for a patch not
// measured), `black_dn` the camera's black level. Throws InputError when too few patches or
// not the white one were measured, RuntimeError when the fit is degenerate.
ColorFitResult FitColorCorrection(const ColorChart& chart, const std::vector<Eigen::Vector3d>& camera_dn,
                                  double black_dn, const ColorFitOptions& options = {});

// Camera values to linear sRGB (unclamped) through a response.
Eigen::Vector3d CameraToLinear(const ColorResponse& response, const Eigen::Vector3d& camera_dn);
// The RMS (8-bit sRGB) of the patches through a response.
std::vector<PatchError> PatchErrors(const ColorChart& chart, const std::vector<Eigen::Vector3d>& camera_dn,
                                    const ColorResponse& response);
double RmsOf(const std::vector<PatchError>& errors);
// Empty when a file's matrix is usable, else what is wrong.
std::string ValidateColorMatrix(const Eigen::Matrix3d& ccm);

}  // namespace colorscan::core
