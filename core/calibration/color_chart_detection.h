#pragma once
// Finding a color chart in a color picture (no pose is given): the patches are bright squares
// separated by the dark board, so the picture is thresholded at several levels and every
// convex four-cornered blob of a patch's size becomes a candidate; the candidates that fall on
// one lattice of the chart's pitch (grown from each candidate in turn, refitting the
// chart-to-image homography) give the grid, the chart's layout its size, and the published
// brightness of the patches its orientation. Each patch is then averaged over its inner
// region. A grid that does not fit the chart, or an orientation that is not clear, is refused
// with the reason.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/color_chart.h"
#include "core/image/image.h"

namespace colorscan::core {

struct ColorChartDetectionOptions {
  double min_patch_px = 12;            // a patch's side in the picture, at least
  double inner_fraction = 0.6;         // of a patch's side averaged (its middle)
  double min_orientation_margin = 0.1; // correlation lead of the best orientation over the next
  double min_orientation_correlation = 0.8;
};

struct ColorChartDetection {
  bool found = false;
  std::string reason;                            // when not found
  Eigen::Matrix3d image_from_chart = Eigen::Matrix3d::Identity();  // homography, chart mm -> px
  int patches_outlined = 0;                      // patches whose own outline was found
  double outline_rms_px = 0;                     // outline corners against the homography
  std::vector<Eigen::Vector3d> patch_dn;         // mean RGB per patch, chart order; NaN if not measured
  std::vector<std::string> unmeasured;           // why a patch has no value (name: reason)
};

// `rgb` is a demosaiced color picture (3 channels).
ColorChartDetection DetectColorChart(const Image8& rgb, const ColorChart& chart,
                                     const ColorChartDetectionOptions& options = {});

}  // namespace colorscan::core
