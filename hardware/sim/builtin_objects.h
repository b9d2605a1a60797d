#pragma once
// The simulated rig's built-in meshes.

#include <string>
#include <vector>

#include "core/geometry/point_cloud.h"
#include "hardware/sim/sim_gloss.h"

namespace colorscan::hw::sim {

// A colored figurine of about 120 mm (object coordinates, centred on the origin, z up):
// a body with ears, a snout, eye dents and a waist groove (concave regions), ripples of varied
// curvature, and a painted pattern with bright, dark and colored patches and stripes, all with
// smooth edges a few tenths of a millimetre wide (a printed texture, not a step).
core::TriangleMesh MakeFigurine();

// Issue 5's hard cases for registration (builtin_objects_hard.cc), each about 0.5 mm between
// vertices. The pebble: an ellipsoid of 72 x 56 x 44 mm with three different axes, so a half
// turn about any axis maps it onto itself (a flipped frame fits an upright one geometrically),
// broken only by a 1.2 mm dent, a 0.8 mm bump and painted spots.
core::TriangleMesh MakePebble();
// The vase: about 70 x 60 x 100 mm, a rounded body with a lip, a ridge band, a boss and a dent;
// its lower part and a wide panel (about 45 % of the surface) are near-black lacquer
// (sRGB 38, 36, 40: about 2 % reflectance), which returns a laser line of about 4 DN.
core::TriangleMesh MakeDarkVase();

// The built-in object of that name: "figurine", "pebble" or "dark-vase" (the rig file's
// scene.object). Throws core::InputError naming the known ones.
core::TriangleMesh MakeBuiltinObject(const std::string& name);

// The gloss of a built-in object per vertex of its mesh (sim_gloss.h): the dark vase's black
// lacquer is glossy (k_s 0.06, exponent 300: where the mirror geometry lines up its laser line
// is about 110 times its diffuse return and saturates the sensor, its highlight in the colour
// picture about 4 degrees wide), everything else is matt (empty).
std::vector<Gloss> BuiltinObjectGloss(const std::string& name, const core::TriangleMesh& mesh);

// The plinth the object rests on, in world coordinates: a cylinder whose top is the disc of
// `radius_mm` around `center_xy_mm` at z = 0.
core::TriangleMesh MakePlinth(double center_x_mm, double center_y_mm, double radius_mm, double height_mm);

// A UV sphere and a rectangle, for tests and examples.
core::TriangleMesh MakeSphere(const Eigen::Vector3f& center_mm, float radius_mm, int rings, core::Rgb8 color);
core::TriangleMesh MakeRectangle(const Eigen::Vector3f& corner_mm, const Eigen::Vector3f& edge_u_mm,
                                 const Eigen::Vector3f& edge_v_mm, int cells_u, int cells_v, core::Rgb8 color);

}  // namespace colorscan::hw::sim
