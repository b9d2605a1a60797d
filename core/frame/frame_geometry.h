#pragma once
// Frame geometry from the organized grid (docs ARCHITECTURE.md, data flow step 6): isolated
// outliers removed, normals and curvature from grid neighbours, and a triangle mesh of the
// grid that never bridges a depth jump or a shadow.
//
// The grid's columns are the laser steps that hold points (a sweep taken with a step stride
// has empty steps between them; neighbours are the next filled steps) and its rows the image
// rows. Two grid neighbours are "connected" when both are valid and closer than
// max_edge_factor times the frame's median distance between neighbours in that direction (a
// depth jump or the far side of a shadow is much farther away than the sampling step).

#include <Eigen/Core>

#include "core/frame/organized_frame.h"
#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct FrameGeometryOptions {
  // Neighbours farther apart than this multiple of the median neighbour distance (per grid
  // direction) are not connected (> 1).
  double max_edge_factor = 4.0;
  // A point connected to fewer of its 8 grid neighbours than this is an isolated outlier and
  // left out (0..8; 0 keeps every point).
  int min_connected_neighbors = 2;
  // Half-size of the grid neighbourhood for normals and curvature (1..5: 3x3 .. 11x11).
  int neighborhood_radius = 2;
  bool normals = true, curvature = true, faces = true;

  std::string Validate() const;
};

// The valid points of the frame as a cloud with colors, quality and organized index, plus
// (as asked) normals facing `viewpoint_mm` (the camera centre), curvature as the surface
// variation lambda0 / (lambda0 + lambda1 + lambda2) of the neighbourhood's covariance
// (Pauly et al. 2002: 0 on a plane, at most 1/3), and faces counter-clockwise seen from the
// viewpoint. Throws InputError for invalid options.
PointCloud FramePointCloud(const OrganizedFrame& frame, const Eigen::Vector3f& viewpoint_mm,
                           const FrameGeometryOptions& options = {});

}  // namespace colorscan::core
