#pragma once
// How good a merged mesh is against a simulated project's ground truth (evaluation only, like
// merge_accuracy.h): holes where some frame saw the surface, and seams along the borders
// between the frames' contributions (issue 5: "mesh free of seams and of holes where some
// frame saw the surface").

#include <vector>

#include "app/evaluation/ground_truth.h"
#include "core/geometry/point_cloud.h"

namespace colorscan::app {

struct MeshAccuracyOptions {
  float covered_mm = 0.5f;       // a seen true-surface sample is covered when the mesh passes this close
  float mesh_sample_mm = 0.2f;   // spacing of the points spread over the mesh's triangles
  float seen_mm = 1.5f;          // a mesh vertex is seen by a frame with a point (at its true pose) this close (wider than the gaps between a sparse scan's lines)
};

struct MeshAccuracy {
  double coverage = 0;  // share (0..1) of the true surface some frame saw that the mesh covers
  // Steps across the mesh's edges of the color error (mesh color minus true color, mean
  // absolute over the three 8-bit channels) and of the geometric error (the vector from the
  // true surface to the vertex, mm): on border edges, whose two vertices are seen by different
  // sets of frames, and on interior edges (the same set). A seam is a border step above the
  // interior step.
  double border_color_step = 0, interior_color_step = 0;
  double border_geometry_step_mm = 0, interior_geometry_step_mm = 0;
  std::size_t border_edges = 0, interior_edges = 0;
};

// `mesh` in the model frame; frames in their own (world) coordinates, as written by the scan.
MeshAccuracy MeasureMeshAccuracy(const core::TriangleMesh& mesh, const std::vector<core::PointCloud>& frames,
                                 const GroundTruth& truth, const MeshAccuracyOptions& options = {});

}  // namespace colorscan::app
