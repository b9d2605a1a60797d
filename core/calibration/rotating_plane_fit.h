#pragma once
// Beyond the paper: the laser plane turned about a fixed axis, one model for the whole sweep
// (core::RotatingPlaneModel: plane(k) = plane_at_zero turned about the axis by k * step_deg),
// fitted to the laser points of every step at once. Steps whose line lies on one target plane
// only (a line cannot fix a plane by itself) still constrain the model, so it serves every
// step of the sweep, also those no plane could be fitted for.

#include <vector>

#include <Eigen/Core>

#include "core/calibration/calibration.h"

namespace colorscan::core {

struct StepPoints {
  int step = 0;
  std::vector<Eigen::Vector3d> points_mm;  // laser points of this step, world frame
};

// A first guess from per-step planes (at least two of different angle): the axis is the
// direction all normals are perpendicular to, its point the least-squares meet of the planes,
// the angle per step the slope of the normals' angles about the axis.
std::optional<RotatingPlaneModel> GuessRotatingPlane(const std::vector<int>& steps,
                                                     const std::vector<Eigen::Vector4d>& planes);

// Levenberg-Marquardt on the signed distances of all points to their step's plane, from
// `guess`. Returns the model and the RMS distance (mm) of the points used.
RotatingPlaneModel FitRotatingPlane(const std::vector<StepPoints>& steps, const RotatingPlaneModel& guess,
                                    double* rms_mm);

}  // namespace colorscan::core
