#pragma once
// Global consistency (issue 5, step 5): frames are nodes (model_from_frame), every pair of
// frames that registered is an edge carrying its measured relative pose and the information
// of its ICP. Gauss-Newton on SE(3) minimises sum_e r_e^T Omega_e r_e with
//   r_ij = log(X_i^-1 X_j Z_ij^-1)    (Z_ij = frame_i_from_frame_j measured, X = model_from_frame)
// so the loop around the object closes; frame `anchor` stays fixed. Edges that disagree with the
// optimum (residual rotation or translation beyond the limits) are dropped and the graph is solved
// again, until every kept edge agrees.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace colorscan::core {

struct PoseGraphEdge {
  int i = 0, j = 0;                      // frames; Z maps frame j's points into frame i
  Eigen::Isometry3d i_from_j = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();  // [rad, mm] in frame i
  bool kept = true;                      // set false when the edge is dropped
  bool ambiguous = false;                // dropped by ResolveGrossConflicts with no evidence against it
  double weight = 1;                     // preference in the spanning tree that seeds the solve (higher first)
};

struct PoseGraphOptions {
  int max_iterations = 30;
  double max_edge_rotation_deg = 0.5;    // a kept edge's residual stays below this ...
  double max_edge_translation_mm = 1.0;  // ... and this (at `centre_mm` of frame i)
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();  // where translation residuals are measured
  int anchor = 0;
  // An edge that misses the spanning tree's poses by more than this (rotation or translation)
  // is no noisy measurement but a contradiction, e.g. the half turn of a nearly symmetric body
  // (docs/merging.md, "Two links that disagree by a half turn"): a least-squares compromise
  // between it and the tree would let the stronger information win, not the right pose, so it
  // is settled before any solve (ResolveGrossConflicts).
  double gross_conflict_deg = 10.0;
  double gross_conflict_mm = 10.0;
  // Edges whose weights differ by less than this cannot be told apart (one consistent triangle
  // is worth 1, overlap adds its share: PruneByTriangles, RegisterFrames).
  double conflict_weight_margin = 1.0;
  // Called after every Gauss-Newton step with the current poses and which frames are
  // connected (the GUI shows the frames moving into place as the graph is solved).
  std::function<void(const std::vector<Eigen::Isometry3d>&, const std::vector<bool>&)> on_iteration;
};

struct PoseGraphResult {
  std::vector<Eigen::Isometry3d> model_from_frame;
  std::vector<bool> connected;  // false: the frame has no kept edge path to the anchor
  int edges_kept = 0, edges_dropped = 0;
  int edges_ambiguous = 0;      // dropped by ResolveGrossConflicts as indistinguishable from their rival
  double max_rotation_residual_deg = 0, max_translation_residual_mm = 0;  // over kept edges
};

// `initial` has one pose per frame (e.g. from a spanning tree of the edges).
PoseGraphResult OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& initial, std::vector<PoseGraphEdge>* edges,
                                  const PoseGraphOptions& options = {});

// Poses from a maximum spanning tree of the kept edges (by `weights`, one per edge) from the
// anchor; frames it cannot reach keep the identity and are marked unconnected.
std::vector<Eigen::Isometry3d> SpanningTreePoses(int frames, const std::vector<PoseGraphEdge>& edges,
                                                 const std::vector<double>& weights, int anchor,
                                                 std::vector<bool>* connected);

// Cycle consistency before any solve: for every triangle of edges (i, j, k) the composed loop
// Z_ij Z_jk Z_ki should be the identity. An edge that takes part in more inconsistent triangles
// than consistent ones is dropped (kept = false); every edge's weight becomes 1 + the number of
// consistent triangles it closes. Returns the number dropped.
int PruneByTriangles(std::vector<PoseGraphEdge>* edges, const PoseGraphOptions& options);

// Gross contradictions between the kept edges, before any solve: an edge e that misses the
// maximum spanning tree's poses grossly (gross_conflict_*) closes a cycle with the tree path
// between its frames, and one edge of that cycle is wrong. The tree keeps the heavier edges, so
// e is the lightest of the cycle: when the path's lightest edges outweigh it by
// conflict_weight_margin, e alone is dropped; otherwise the evidence cannot tell which is
// wrong and e goes together with the path edges within the margin of it, so the frames they
// alone joined stay unregistered (reported) rather than misplaced. Worst conflict first, until
// none is left. Returns the number of edges dropped as indistinguishable (e and its rivals).
int ResolveGrossConflicts(int frames, std::vector<PoseGraphEdge>* edges, const PoseGraphOptions& options);

// Rotation angle (degrees) and translation at a point (mm) of a small relative transform.
double RotationAngleDeg(const Eigen::Isometry3d& t);
double TranslationAtMm(const Eigen::Isometry3d& t, const Eigen::Vector3d& point_mm);

}  // namespace colorscan::core
