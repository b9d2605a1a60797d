#pragma once
// Finding the pits of the two-plane target in a picture (the paper's section 4.1: "each
// centre of a pit can provide a 3D coordinate of a point in space"), and telling which pit is
// which. Each pit's centre comes from an ellipse fitted to sub-pixel points of its edge; the
// pits are indexed by growing a lattice from neighbour to neighbour, one lattice per plane.
// A view that cannot be indexed for sure is refused with the reason, never guessed.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/two_plane_target.h"
#include "core/image/image.h"

namespace colorscan::core {

struct PitDetectionOptions {
  double min_diameter_px = 6;      // smaller dark blobs are not pits (> 0)
  double max_diameter_px = 300;    // larger ones neither (> min_diameter_px)
  double max_edge_rms_px = 0.6;    // edge points' RMS distance from their ellipse (> 0)
  double lattice_tolerance = 0.3;  // a pit may lie this share of the pitch from its predicted place, (0, 0.5)
  double max_missing_share = 0.1;  // pits a plane's grid may miss inside its full extent, [0, 0.5]

  // Empty when valid; otherwise what is wrong, naming the field.
  std::string Validate() const;
};

struct PitObservation {
  TargetPlane plane = TargetPlane::kA;
  int row = 0, column = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // ellipse centre, distorted picture, px
  Eigen::Vector3d x_in_target_mm = Eigen::Vector3d::Zero();
  double edge_rms_px = 0;  // how well the edge fits its ellipse, lower is better
};

struct PitDetection {
  bool accepted = false;
  std::string reason;  // when refused: why, in words a service engineer can act on
  int blobs_found = 0;
  std::vector<PitObservation> pits;
};

// The pits of `target` in one picture (Bayer RG8, mono or RGB). Throws InputError only for
// invalid options or an empty picture; a picture that does not show the target is refused.
PitDetection DetectTwoPlaneTarget(const Image8& picture, PixelFormat format, const TwoPlaneTarget& target,
                                  const PitDetectionOptions& options = {});

}  // namespace colorscan::core
