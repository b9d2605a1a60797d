#include "hardware/sim/builtin_objects.h"

#include <cmath>

namespace colorscan::hw::sim {
namespace {

using Vec3 = Eigen::Vector3d;

double Bump(double angle_distance, double width) {
  return std::exp(-0.5 * angle_distance * angle_distance / (width * width));
}

// Angle between two unit directions.
double AngleBetween(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }

Vec3 Direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Distance from the centre to the figurine's surface along a direction (star-shaped body).
double FigurineRadius(double theta, double phi) {
  const Vec3 d = Direction(theta, phi);
  const double a = 40, b = 33, c = 50;  // ellipsoid semi-axes
  double r = 1.0 / std::sqrt(d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b) + d.z() * d.z() / (c * c));
  r += 14 * Bump(AngleBetween(d, Direction(0.42, 0.95)), 0.17);    // ears
  r += 14 * Bump(AngleBetween(d, Direction(0.42, -0.95)), 0.17);
  r += 9 * Bump(AngleBetween(d, Direction(1.25, 0.0)), 0.22);      // snout
  r -= 4.5 * Bump(AngleBetween(d, Direction(1.02, 0.42)), 0.09);   // eye dents
  r -= 4.5 * Bump(AngleBetween(d, Direction(1.02, -0.42)), 0.09);
  r -= 4.0 * Bump(theta - 1.95, 0.07);                              // waist groove
  r += 1.6 * std::sin(7 * phi) * std::pow(std::sin(theta), 3);      // ripples
  return r;
}

double Smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Vec3 Mix(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }

// The painted pattern, as sRGB in 0..255.
Vec3 FigurineColor(double theta, double phi) {
  const Vec3 beige(205, 176, 138), brown(128, 78, 48), white(242, 240, 232), dark(72, 66, 62),
      blue(96, 128, 205), green(104, 168, 92), red(200, 72, 60);
  Vec3 color = beige;
  // Tabby stripes around the back.
  const double stripe = std::sin(9 * phi + 4 * theta);
  color = Mix(color, brown, Smoothstep(0.45, 0.75, stripe) * Smoothstep(0.6, 1.0, theta));
  // Bright ears and chest.
  const Vec3 d = Direction(theta, phi);
  const double ears = std::max(Bump(AngleBetween(d, Direction(0.42, 0.95)), 0.16),
                               Bump(AngleBetween(d, Direction(0.42, -0.95)), 0.16));
  color = Mix(color, white, Smoothstep(0.35, 0.55, ears));
  color = Mix(color, white, Smoothstep(0.5, 0.7, Bump(AngleBetween(d, Direction(1.6, 0.0)), 0.35)));
  // A blue collar with a red tag, a green checker band below it.
  const double collar = Bump(theta - 1.5, 0.05);
  color = Mix(color, blue, Smoothstep(0.4, 0.6, collar));
  color = Mix(color, red, Smoothstep(0.5, 0.7, Bump(AngleBetween(d, Direction(1.52, 0.0)), 0.08)));
  const double checker = std::sin(12 * phi) * std::sin(30 * theta);
  const double band = Smoothstep(2.05, 2.12, theta) * (1 - Smoothstep(2.3, 2.37, theta));
  color = Mix(color, green, band * Smoothstep(-0.15, 0.15, checker));
  // Dark paws and base.
  color = Mix(color, dark, Smoothstep(2.5, 2.6, theta));
  return color;
}

core::Rgb8 ToRgb8(const Vec3& c) {
  return {static_cast<std::uint8_t>(std::lround(std::clamp(c.x(), 0.0, 255.0))),
          static_cast<std::uint8_t>(std::lround(std::clamp(c.y(), 0.0, 255.0))),
          static_cast<std::uint8_t>(std::lround(std::clamp(c.z(), 0.0, 255.0)))};
}

// Triangulates a (rings+1) x segments vertex grid closed around in the second index, with the
// faces wound so that `flip` turns them over.
void AddGridFaces(core::TriangleMesh& mesh, int first_vertex, int rings, int segments, bool flip) {
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = first_vertex + i * segments + j;
      const int b = first_vertex + i * segments + (j + 1) % segments;
      const int c = a + segments, d = b + segments;
      if (flip) {
        mesh.faces.push_back({a, c, b});
        mesh.faces.push_back({b, c, d});
      } else {
        mesh.faces.push_back({a, b, c});
        mesh.faces.push_back({b, d, c});
      }
    }
  }
}

}  // namespace

core::TriangleMesh MakeFigurine() {
  // About 0.5 mm between vertices: finer than the laser line spacing, so the mesh is the object.
  const int rings = 320, segments = 640;
  core::TriangleMesh mesh;
  for (int i = 0; i <= rings; ++i) {
    // Keep the poles off the exact axis so no triangle degenerates.
    const double theta = std::clamp(M_PI * i / rings, 1e-4, M_PI - 1e-4);
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      mesh.vertices_mm.push_back((FigurineRadius(theta, phi) * Direction(theta, phi)).cast<float>());
      mesh.colors.push_back(ToRgb8(FigurineColor(theta, phi)));
    }
  }
  AddGridFaces(mesh, 0, rings, segments, /*flip=*/true);  // outward normals
  return mesh;
}

core::TriangleMesh MakeSphere(const Eigen::Vector3f& center_mm, float radius_mm, int rings, core::Rgb8 color) {
  core::TriangleMesh mesh;
  const int segments = 2 * rings;
  for (int i = 0; i <= rings; ++i) {
    const double theta = std::clamp(M_PI * i / rings, 1e-4, M_PI - 1e-4);
    for (int j = 0; j < segments; ++j) {
      const Vec3 d = Direction(theta, 2 * M_PI * j / segments);
      mesh.vertices_mm.push_back(center_mm + radius_mm * d.cast<float>());
      mesh.colors.push_back(color);
    }
  }
  AddGridFaces(mesh, 0, rings, segments, /*flip=*/true);
  return mesh;
}

core::TriangleMesh MakeRectangle(const Eigen::Vector3f& corner_mm, const Eigen::Vector3f& edge_u_mm,
                                 const Eigen::Vector3f& edge_v_mm, int cells_u, int cells_v, core::Rgb8 color) {
  core::TriangleMesh mesh;
  for (int i = 0; i <= cells_v; ++i)
    for (int j = 0; j <= cells_u; ++j) {
      mesh.vertices_mm.push_back(corner_mm + edge_u_mm * (float(j) / cells_u) + edge_v_mm * (float(i) / cells_v));
      mesh.colors.push_back(color);
    }
  for (int i = 0; i < cells_v; ++i)
    for (int j = 0; j < cells_u; ++j) {
      const int a = i * (cells_u + 1) + j, b = a + 1, c = a + cells_u + 1, d = c + 1;
      mesh.faces.push_back({a, b, d});
      mesh.faces.push_back({a, d, c});
    }
  return mesh;
}

core::TriangleMesh MakePlinth(double center_x_mm, double center_y_mm, double radius_mm, double height_mm) {
  core::TriangleMesh mesh;
  const core::Rgb8 grey{158, 156, 150};
  const int segments = 360, top_rings = 60, side_rings = 20;
  const auto at = [&](double r, double phi, double z) {
    return Eigen::Vector3f(float(center_x_mm + r * std::cos(phi)), float(center_y_mm + r * std::sin(phi)), float(z));
  };
  // Top disc as concentric rings (no long triangles), then the side wall down to -height.
  for (int i = 0; i <= top_rings; ++i) {
    const double r = std::max(radius_mm * i / top_rings, 1e-3);
    for (int j = 0; j < segments; ++j) mesh.vertices_mm.push_back(at(r, 2 * M_PI * j / segments, 0.0));
  }
  for (int i = 1; i <= side_rings; ++i)
    for (int j = 0; j < segments; ++j)
      mesh.vertices_mm.push_back(at(radius_mm, 2 * M_PI * j / segments, -height_mm * i / side_rings));
  mesh.colors.assign(mesh.vertices_mm.size(), grey);
  AddGridFaces(mesh, 0, top_rings + side_rings, segments, /*flip=*/true);
  return mesh;
}

}  // namespace colorscan::hw::sim
