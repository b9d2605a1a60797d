#pragma once
// The target surface near each point as a quadric height field over its tangent plane, so the
// fine ICP measures a source point's distance to the curved surface instead of to the plane.
// Why: on a smooth body the point-to-plane distance to the nearest sample q overstates the gap
// by about d^2 / 2R (d the tangential offset from q, R the radius of curvature): under a
// micrometre at 0.5 mm spacing, but a smooth ellipsoid pins some rotations so weakly (a
// rotation of 0.1 degrees moves its overlapping surface by about a micrometre) that this
// bias alone turned pairs by 0.1-0.5 degrees (docs/merging.md, "Why the smooth bodies'
// rotations were weak").

#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"
#include "core/registration/point_tree.h"

namespace colorscan::core {

// h(u, v) = c0 + c1 u + c2 v + c3 u^2 + c4 u v + c5 v^2 along the normal n, with u, v the
// coordinates along e1 and e2 = n x e1 from the point q.
struct LocalQuadric {
  Eigen::Vector3f e1 = Eigen::Vector3f::Zero();
  Eigen::Matrix<float, 6, 1> c = Eigen::Matrix<float, 6, 1>::Zero();
};

// One quadric per point of `cloud` (which needs normals), least squares over its `neighbours`
// nearest points. A point whose neighbourhood cannot carry the fit gets the plane (c = 0).
std::vector<LocalQuadric> FitLocalQuadrics(const PointCloud& cloud, const PointTree& tree, int neighbours = 20);

// The signed distance of `p_mm` from the quadric of point q (normal n), and its gradient.
double QuadricResidual(const LocalQuadric& quadric, const Eigen::Vector3d& q_mm, const Eigen::Vector3d& n,
                       const Eigen::Vector3d& p_mm, Eigen::Vector3d* gradient);

}  // namespace colorscan::core
