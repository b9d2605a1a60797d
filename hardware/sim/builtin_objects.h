#pragma once
// The simulated rig's built-in meshes.

#include "core/geometry/point_cloud.h"

namespace colorscan::hw::sim {

// A colored figurine of about 120 mm (object coordinates, centred on the origin, z up):
// a body with ears, a snout, eye dents and a waist groove (concave regions), ripples of varied
// curvature, and a painted pattern with bright, dark and colored patches and stripes, all with
// smooth edges a few tenths of a millimetre wide (a printed texture, not a step).
core::TriangleMesh MakeFigurine();

// The plinth the object rests on, in world coordinates: a cylinder whose top is the disc of
// `radius_mm` around `center_xy_mm` at z = 0.
core::TriangleMesh MakePlinth(double center_x_mm, double center_y_mm, double radius_mm, double height_mm);

// A UV sphere and a rectangle, for tests and examples.
core::TriangleMesh MakeSphere(const Eigen::Vector3f& center_mm, float radius_mm, int rings, core::Rgb8 color);
core::TriangleMesh MakeRectangle(const Eigen::Vector3f& corner_mm, const Eigen::Vector3f& edge_u_mm,
                                 const Eigen::Vector3f& edge_v_mm, int cells_u, int cells_v, core::Rgb8 color);

}  // namespace colorscan::hw::sim
