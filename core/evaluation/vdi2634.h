#pragma once
// The acceptance figures of VDI/VDE 2634 part 2 (optical 3D measuring systems with area
// scanning) from the scanned points of one artifact position:
//   PF  probing error form: range of the radial residuals of a least-squares sphere fit;
//   PS  probing error size: measured minus calibrated diameter;
//   SD  sphere-spacing error: measured minus calibrated distance of the two sphere centres;
//   F   flatness measurement error: range of the signed distances from the least-squares plane.
// Which points are used: a RANSAC search finds each sphere (radius within 10 % of the
// calibrated one) or the plate's plane among all the scan's points; the points within
// `band_mm` of it are fitted by least squares, selected again around that fit and refitted;
// then the guideline's outlier allowance removes the 0.3 % of them with the largest residual
// and the final fit gives the figures. On the plate, the points within edge_margin_mm of the
// measured face's outline (its extent along the face's two principal directions) are left out
// first: at an edge the laser line falls partly off the face and its points sink by up to
// 0.5 mm, which is the edge's shape, not the face's flatness. So a residual beyond band_mm is never seen: PF and F
// are at most 2 band_mm, and a figure near that bound means the band hid part of the error.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/evaluation/artifact.h"
#include "core/evaluation/shape_fit.h"

namespace colorscan::core {

struct CheckFitOptions {
  double band_mm = 0.5;           // points this close to the robust shape are the shape's
  double outlier_share = 0.003;   // the guideline's allowance: 0.3 % of the points; 0 keeps all
  double edge_margin_mm = 2.0;    // the plate: its face's points this close to its outline are left out
  std::size_t min_points = 200;   // fewer points on a sphere or the plate: not measured
  RansacOptions ransac;
};

struct SphereFigures {
  Sphere fit;
  std::size_t points_used = 0, points_removed = 0;  // removed: the 0.3 % outliers
  double calibrated_diameter_mm = 0;
  double rms_mm = 0;         // of the radial residuals (how much of PF is noise)
  double form_error_mm = 0;  // PF
  double size_error_mm = 0;  // PS
};

struct SphereBarFigures {
  std::array<SphereFigures, 2> spheres;
  double distance_mm = 0;
  double spacing_error_mm = 0;  // SD
};

struct PlateFigures {
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // (n, d), n.p + d = 0
  std::size_t points_used = 0, points_removed = 0;
  double rms_mm = 0;             // of the signed distances
  double flatness_error_mm = 0;  // F
};

// Throws RuntimeError naming what could not be found (a sphere, the plate) in the points.
SphereBarFigures MeasureSphereBar(const std::vector<Eigen::Vector3d>& points, const CheckArtifact& bar,
                                  const CheckFitOptions& options = {});
PlateFigures MeasureFlatPlate(const std::vector<Eigen::Vector3d>& points, const CheckArtifact& plate,
                              const CheckFitOptions& options = {});

}  // namespace colorscan::core
