#pragma once
// Fine registration (issue 5, step 4; the "optimum adjustment" of the paper's section 6,
// step 4): ICP that minimises, over the rigid motion of the source,
//   (1 - lambda) sum w_i (n_i . (T p_i - q_i))^2  +  lambda sum w_i (C_q(T p_i) - g I_p)^2
// the point-to-plane distance (Chen and Medioni 1992) plus a photometric term (Park, Zhou and
// Koltun, ICCV 2017): C_q is the target's luminance continued along its tangent plane by its
// local gradient, g the source-to-target exposure gain (re-estimated each iteration, so a
// brightness change between frames costs nothing). Weights w_i are Cauchy (robust to outliers);
// pairs farther than the level's distance or with opposing normals are dropped (partial
// overlap). Levels run coarse to fine on voxel-downsampled clouds.

#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/point_cloud.h"
#include "core/registration/local_quadric.h"
#include "core/registration/point_tree.h"

namespace colorscan::core {

struct IcpLevel {
  float voxel_mm = 1.0f;          // both clouds are downsampled to this (0: used as given)
  float max_distance_mm = 2.0f;   // farther pairs are dropped
  int max_iterations = 30;
  bool photometric = true;        // the color term applies at this level (when color_weight > 0)
  // An iteration that moves less than this (radians, and mm) ends the level. A coarse level
  // only has to bring the next one within its reach, so it may stop far earlier than the
  // finest one, whose result is the pose (measured: docs/merging.md, "Speed").
  double stop_rotation_rad = 1e-6;
  double stop_translation_mm = 1e-5;
  // Scale of the Cauchy weight (mm): pairs much farther from the plane than this count little.
  // 0: a third of max_distance_mm.
  double robust_scale_mm = 0;
  // The chromaticity term (IcpOptions::chromaticity_weight) applies at this level.
  bool chromaticity = false;
};

struct IcpOptions {
  // Color guides the coarse levels (where geometry alone can slide along smooth, symmetric
  // regions); the finest level has no luminance term: shading changes as the object turns under
  // the rig's light, so a luminance term there pulls by a few hundredths of a degree (measured,
  // docs/merging.md). It may have the shading-free chromaticity term (chromaticity_weight).
  std::vector<IcpLevel> levels = {{2.0f, 6.0f, 20, true, 1e-4, 1e-3},
                                   {1.0f, 2.0f, 20, true, 2e-5, 2e-4},
                                   {0.5f, 0.8f, 30, false, 5e-6, 5e-5, 0, true}};
  double color_weight = 0.05;        // lambda above, 0..1 (0: geometry only)
  // A shading-free color term on the levels that ask for it (the finest): mu sum w_i |X_q(T p_i)
  // - X_p|^2 added to the objective above, X = (r, g) / (r + g + b) the chromaticity, continued
  // along each target point's tangent plane by its gradient as the luminance is (Park et al.
  // 2017, Eq. 10, with chromaticity for intensity). Shading scales r, g and b alike, so X does not
  // change as the object turns under the light (the luminance does: docs/merging.md), and the
  // paint's borders pin the sliding a smooth body's geometry leaves free. Units: mm^2 per unit
  // of chromaticity squared. 0: off. Off by default: on 16-frame sim:ideal scans (mu = 10) it
  // took the dark vase's worst frame from 0.069-0.071 to 0.058-0.063 degrees but left the
  // pebble's at 0.20-0.22 and made the pebble on sim (speckle on) worse (docs/merging.md).
  double chromaticity_weight = 0;
  // Cauchy scale of the chromaticity residual: pairs whose colors differ much more than this
  // (a highlight, a dark point's noise) count little.
  double chromaticity_robust_scale = 0.03;
  float max_normal_angle_deg = 60;   // pairs whose normals differ more are dropped
  // Per level, an even subsample of the source beyond this: 6000 points spread over a frame
  // pin the pose far below the floors (0.05 degrees, 0.05 mm), and the nearest-neighbour
  // queries of the pairs are most of a merge's time (docs/merging.md, "Speed").
  int max_source_points = 6000;
  // After a level whose share of paired source points is below this, the finer levels are not
  // run (they pair fewer, with shorter reaches): a pair that cannot become an edge costs one
  // coarse level. 0: every level runs.
  double abandon_below_fitness = 0;
  bool drop_boundary_pairs = true;   // drop pairs with a point on either cloud's edge
  // On the finest level, distances to each target point's local quadric instead of its tangent
  // plane (local_quadric.h). Off by default: it took the pebble's worst frame from 0.19-0.23 to
  // 0.12-0.18 degrees, but on the sparse 7-frame project (every third laser step) it made the
  // worst 0.045 -> 0.127 degrees (docs/merging.md).
  bool point_to_quadric = false;
};

struct IcpResult {
  Eigen::Isometry3d target_from_source = Eigen::Isometry3d::Identity();
  double fitness = 0;        // share of source points paired at the last level (higher is better)
  double rms_mm = 0;         // point-to-plane RMS of the pairs at the last level (lower is better)
  double color_rms = 0;      // luminance RMS of the pairs after the gain, 0..1 (lower is better)
  double gain = 1;           // target luminance over source luminance
  std::size_t pairs = 0;
  // Gauss-Newton information of the last level's point-to-plane term, for a left perturbation
  // [rotation (rad), translation (mm)] of the transform in target coordinates.
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
};

// A cloud prepared to be an ICP target at one level: its k-d tree, and for the photometric
// term its luminance and the luminance gradient in each tangent plane (least squares over the
// neighbours of d . P(q_j - q) = I_j - I_q with n . d = 0, Park et al. 2017, Eq. 10).
struct IcpTarget {
  PointCloud cloud;  // with normals
  PointTree tree;
  std::vector<float> luma;               // 0..1; empty without colors
  std::vector<Eigen::Vector3f> gradient; // per mm; empty without colors
  // Chromaticity (r, g) / (r + g + b) and its tangent-plane gradient (one row per channel, per
  // mm), fitted as the luminance's; chroma_valid is 0 where the point is too dark for its
  // chromaticity to mean anything (empty without colors).
  std::vector<Eigen::Vector2f> chroma;
  std::vector<Eigen::Matrix<float, 2, 3>> chroma_gradient;
  std::vector<char> chroma_valid;
  // Points on the edge of the scanned surface (their neighbours lie to one side): pairs that
  // involve one are dropped, since beyond a frame's edge the nearest point is not the partner.
  std::vector<char> boundary;
  std::vector<LocalQuadric> quadrics;    // one per point (FitLocalQuadrics); empty without normals
  explicit IcpTarget(PointCloud c);      // builds the tree, the boundary flags and, with colors, the gradients
};

// The same registration on clouds already downsampled and prepared, one per level, coarse to
// fine (levels[k].voxel_mm is then not used). Registering many pairs of the same frames this
// way prepares each frame once.
IcpResult RefineIcpPrepared(const std::vector<const IcpTarget*>& source_levels,
                            const std::vector<const IcpTarget*>& target_levels,
                            const Eigen::Isometry3d& initial_target_from_source, const IcpOptions& options);

// Both clouds need normals at full resolution (EstimateNormals); the target's are used for the
// plane term. Colors are used when both have them.
IcpResult RefineIcp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& initial_target_from_source,
                    const IcpOptions& options = {});

}  // namespace colorscan::core
