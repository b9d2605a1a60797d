#pragma once
// Moving fused points onto the surface that ALL frames' points describe around them (a moving
// least squares projection, Alexa et al. 2003, with a robust weighted plane as the local surface).
// Why: with speckle each frame's points scatter about 1.3x the speckle limit across the
// surface, independently per frame (a new pose draws a new pattern, hardware/sim/speckle.h),
// and the grains are small. A voxel average only averages what falls into its cell: a point
// pushed off the surface by the noise lands in a cell no other frame reaches and is kept as it
// is, so the cells fed by one frame were worse than the frames (docs/merging.md, "Speckle").
// A fit over a radius spans several grains and every frame that saw the place, and a point
// far off the fit along its normal (a stray sample, a mixed pixel at a silhouette) is
// down-weighted instead of averaged in.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/registration/point_tree.h"

namespace colorscan::core {

struct SurfaceProjectionOptions {
  // The fit's neighbourhood over all frames' points. It must span several laser steps (about
  // 0.35 mm apart on the default rig at every step) and rows (0.13 mm): 0.8 mm took the demo's
  // model from 0.072 to 0.029 mm on `sim` (docs/merging.md, "Speckle").
  float radius_mm = 0.8f;
  int min_points = 12;          // fewer neighbours: the point stays where it is
  int robust_iterations = 2;    // refits with the residuals' Tukey weights
  float tukey_sigmas = 4.685f;  // Tukey's biweight constant, in robust sigmas of the residuals
  std::string Validate() const; // empty when valid, else names the bad field
};

struct SurfaceProjection {
  std::vector<Eigen::Vector3f> positions_mm;  // one per query point: on the fitted surface
  std::vector<Eigen::Vector3f> normals;       // the fit's normal there (sign arbitrary; zero where not fitted)
  std::size_t fitted = 0;                     // queries that had enough neighbours to be moved
};

// Projects every `queries` point onto the robust weighted plane fitted to the
// `samples` within radius_mm of it; `sample_weights` (one per sample, >= 0) scale each
// sample's share, empty for all equal. Throws InputError for invalid options.
SurfaceProjection ProjectOntoLocalSurface(const std::vector<Eigen::Vector3f>& queries, const PointTree& samples,
                                          const std::vector<float>& sample_weights,
                                          const SurfaceProjectionOptions& options = {});

}  // namespace colorscan::core
