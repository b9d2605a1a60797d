// The two built-in objects of issue 5's quality section that are hard to register: a nearly
// symmetric pebble and a vase with large dark and shiny areas (builtin_objects.h).
#include <cmath>

#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/builtin_artifacts.h"

#include "core/common/errors.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 Direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

double AngleBetween(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }
double Bump(double distance, double width) { return std::exp(-0.5 * distance * distance / (width * width)); }
double Smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
Vec3 Mix(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }

core::Rgb8 ToRgb8(const Vec3& c) {
  return {static_cast<std::uint8_t>(std::lround(std::clamp(c.x(), 0.0, 255.0))),
          static_cast<std::uint8_t>(std::lround(std::clamp(c.y(), 0.0, 255.0))),
          static_cast<std::uint8_t>(std::lround(std::clamp(c.z(), 0.0, 255.0)))};
}

// A star-shaped closed surface r(theta, phi) with outward faces, about 0.5 mm between vertices.
template <class Radius, class Color>
core::TriangleMesh StarShapedMesh(int rings, int segments, Radius radius, Color color) {
  core::TriangleMesh mesh;
  for (int i = 0; i <= rings; ++i) {
    const double theta = std::clamp(M_PI * i / rings, 1e-4, M_PI - 1e-4);  // no degenerate pole triangles
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      const Vec3 vertex = radius(theta, phi) * Direction(theta, phi);
      mesh.vertices_mm.push_back(vertex.cast<float>());
      mesh.colors.push_back(ToRgb8(color(theta, phi)));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments, c = a + segments, d = b + segments;
      mesh.faces.push_back({a, c, b});
      mesh.faces.push_back({b, c, d});
    }
  return mesh;
}

// The pebble: an ellipsoid with three different axes, so it is its own image under a half turn
// about any of them (an upright and a flipped frame fit each other as well as the right way
// round), broken only by a shallow dent, a low bump and the paint.
double PebbleRadius(double theta, double phi) {
  const Vec3 d = Direction(theta, phi);
  const double a = 36, b = 28, c = 22;
  double r = 1.0 / std::sqrt(d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b) + d.z() * d.z() / (c * c));
  r -= 1.2 * Bump(AngleBetween(d, Direction(0.9, 2.2)), 0.10);
  r += 0.8 * Bump(AngleBetween(d, Direction(2.0, -0.6)), 0.12);
  return r;
}

// Painted spots at fixed, irregular places (none mirrors another under a half turn), on a
// warm grey stone.
Vec3 PebbleColor(double theta, double phi) {
  struct Spot { double theta, phi, width; Vec3 color; };
  static const Spot spots[] = {
      {0.35, 0.4, 0.16, {190, 70, 60}},   {0.8, 2.6, 0.12, {70, 110, 190}},  {1.3, -1.1, 0.2, {90, 160, 90}},
      {1.7, 1.2, 0.1, {230, 200, 80}},    {2.2, 3.0, 0.15, {120, 70, 150}},  {2.7, -2.4, 0.12, {60, 60, 60}},
      {1.1, 0.3, 0.08, {240, 240, 235}},  {1.9, -2.9, 0.09, {200, 120, 50}}, {0.6, -1.9, 0.11, {60, 150, 170}}};
  const Vec3 d = Direction(theta, phi);
  Vec3 color(172, 160, 146);
  for (const Spot& s : spots) color = Mix(color, s.color, Smoothstep(0.35, 0.6, Bump(AngleBetween(d, Direction(s.theta, s.phi)), s.width)));
  // A thin painted meridian on one side only.
  color = Mix(color, Vec3(40, 40, 90), Bump(std::remainder(phi - 1.9, 2 * M_PI), 0.02) * Smoothstep(0.4, 0.8, theta) *
                                           (1 - Smoothstep(2.2, 2.6, theta)));
  return color;
}

// The vase: a rounded body with a flared lip, a ridge band and a boss; the lower body and a
// wide panel are glossy black lacquer (BuiltinObjectGloss), the rest a matt glaze with a printed band.
double VaseRadius(double theta, double phi) {
  const Vec3 d = Direction(theta, phi);
  // A superellipsoid (exponent 3): flatter flanks than an ellipsoid, rounded edges.
  const double a = 34, b = 30, c = 46, p = 3;
  double r = 1.0 / std::pow(std::pow(std::abs(d.x() / a), p) + std::pow(std::abs(d.y() / b), p) +
                                std::pow(std::abs(d.z() / c), p), 1.0 / p);
  r += 3.0 * Bump(theta - 0.55, 0.08);                              // the lip
  r += 1.5 * Bump(theta - 1.75, 0.035);                             // the ridge band
  r += 5.0 * Bump(AngleBetween(d, Direction(1.3, 0.8)), 0.14);      // the boss
  r -= 2.0 * Bump(AngleBetween(d, Direction(1.15, -2.0)), 0.10);    // a dent
  return r;
}

double VaseDarkness(double theta, double phi) {
  const double lower = Smoothstep(1.85, 1.95, theta);
  const double panel = Smoothstep(0.6, 0.8, std::cos(phi - 2.6)) * Smoothstep(0.7, 0.8, theta);
  return std::max(lower, panel);
}

Vec3 VaseColor(double theta, double phi) {
  const Vec3 glaze(214, 196, 160), print(160, 60, 40), lacquer(38, 36, 40);
  const Vec3 d = Direction(theta, phi);
  Vec3 color = glaze;
  color = Mix(color, print, Smoothstep(0.3, 0.6, std::sin(10 * phi) * Bump(theta - 1.25, 0.12)));
  color = Mix(color, Vec3(70, 120, 170), Smoothstep(0.4, 0.6, Bump(AngleBetween(d, Direction(1.0, -0.9)), 0.12)));
  color = Mix(color, lacquer, VaseDarkness(theta, phi));
  // A few gold flecks in the lacquer, so the dark areas are not featureless.
  color = Mix(color, Vec3(200, 170, 90), Smoothstep(0.7, 0.9, std::sin(23 * phi) * std::sin(17 * theta)) *
                                             VaseDarkness(theta, phi) * 0.6);
  return color;
}

// The lacquer's gloss (a clear coat: about 4-6 % specular reflection at normal incidence) follows
// its darkness; the glaze and the print stay matt.
constexpr float kLacquerSpecular = 0.06f, kLacquerShininess = 300.f;

Gloss VaseGlossAt(const Eigen::Vector3f& vertex_mm) {
  const Vec3 d = vertex_mm.cast<double>().normalized();
  const double theta = std::acos(std::clamp(d.z(), -1.0, 1.0)), phi = std::atan2(d.y(), d.x());
  return {float(kLacquerSpecular * VaseDarkness(theta, phi)), kLacquerShininess};
}

}  // namespace

std::vector<Gloss> BuiltinObjectGloss(const std::string& name, const core::TriangleMesh& mesh) {
  std::vector<Gloss> gloss;
  if (name != "dark-vase") return gloss;
  gloss.reserve(mesh.vertices_mm.size());
  for (const Eigen::Vector3f& vertex : mesh.vertices_mm) gloss.push_back(VaseGlossAt(vertex));
  return gloss;
}

core::TriangleMesh MakePebble() {
  return StarShapedMesh(150, 460, PebbleRadius, PebbleColor);
}

core::TriangleMesh MakeDarkVase() {
  return StarShapedMesh(300, 460, VaseRadius, VaseColor);
}

bool IsBuiltinObject(const std::string& name) { return name == "figurine" || name == "pebble" || name == "dark-vase" ||
                                                    IsBuiltinArtifact(name); }

core::TriangleMesh MakeBuiltinObject(const std::string& name) {
  if (name == "figurine") return MakeFigurine();
  if (name == "pebble") return MakePebble();
  if (name == "dark-vase") return MakeDarkVase();
  if (IsBuiltinArtifact(name)) return MakeBuiltinArtifact(name);  // the check's sphere bar and flat plate
  throw core::InputError("unknown built-in object '" + name + "' (expected figurine, pebble or dark-vase)");
}

}  // namespace colorscan::hw::sim
