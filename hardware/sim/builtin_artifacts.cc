#include "hardware/sim/builtin_artifacts.h"

#include <nlohmann/json.hpp>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "hardware/sim/builtin_objects.h"

namespace colorscan::hw::sim {
namespace {

// Sizes of the sphere bar (the nominal values of resources/artifacts/sphere-bar.json): two
// matte spheres of 25 mm on stems 90 mm apart, above a bar, so that the bar's points stay well
// away from the spheres' surfaces (VDI/VDE 2634-2 asks for the sphere's points alone).
constexpr double kSphereDiameterMm = 25.0, kSphereSpacingMm = 90.0, kSphereCenterZMm = 40.0;
constexpr double kBarLengthMm = 120.0, kBarWidthMm = 10.0, kBarHeightMm = 8.0, kStemRadiusMm = 2.5;
// The flat plate (resources/artifacts/flat-plate.json): 100 x 80 x 6 mm on a 40 mm block, so
// its top lies near the middle of the camera's view.
constexpr double kPlateLengthMm = 100.0, kPlateWidthMm = 80.0, kPlateThicknessMm = 6.0, kPedestalMm = 40.0;

const core::Rgb8 kMatteWhite{205, 205, 200}, kBarGrey{120, 118, 115};

void Append(core::TriangleMesh& mesh, const core::TriangleMesh& part) {
  const auto offset = static_cast<std::int32_t>(mesh.vertices_mm.size());
  mesh.vertices_mm.insert(mesh.vertices_mm.end(), part.vertices_mm.begin(), part.vertices_mm.end());
  mesh.colors.insert(mesh.colors.end(), part.colors.begin(), part.colors.end());
  for (auto face : part.faces) mesh.faces.push_back({face[0] + offset, face[1] + offset, face[2] + offset});
}

// A closed box between two corners, its faces cut into cells of about `cell_mm`.
core::TriangleMesh MakeBox(const Eigen::Vector3f& low, const Eigen::Vector3f& high, float cell_mm, core::Rgb8 color) {
  const Eigen::Vector3f size = high - low;
  const auto cells = [&](float length) { return std::max(1, static_cast<int>(std::ceil(length / cell_mm))); };
  const Eigen::Vector3f ex(size.x(), 0, 0), ey(0, size.y(), 0), ez(0, 0, size.z());
  core::TriangleMesh box;
  Append(box, MakeRectangle(low, ex, ey, cells(size.x()), cells(size.y()), color));       // bottom
  Append(box, MakeRectangle(low + ez, ex, ey, cells(size.x()), cells(size.y()), color));  // top
  Append(box, MakeRectangle(low, ex, ez, cells(size.x()), cells(size.z()), color));       // front
  Append(box, MakeRectangle(low + ey, ex, ez, cells(size.x()), cells(size.z()), color));
  Append(box, MakeRectangle(low, ey, ez, cells(size.y()), cells(size.z()), color));       // sides
  Append(box, MakeRectangle(low + ex, ey, ez, cells(size.y()), cells(size.z()), color));
  return box;
}

// An open cylinder about the vertical through (x, y), from z0 to z1.
core::TriangleMesh MakeStem(double x_mm, double y_mm, double radius_mm, double z0_mm, double z1_mm) {
  core::TriangleMesh stem;
  const int segments = 48, rings = 8;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments, z = z0_mm + (z1_mm - z0_mm) * i / rings;
      stem.vertices_mm.emplace_back(float(x_mm + radius_mm * std::cos(phi)), float(y_mm + radius_mm * std::sin(phi)),
                                    float(z));
      stem.colors.push_back(kBarGrey);
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments, c = a + segments, d = b + segments;
      stem.faces.push_back({a, b, d});
      stem.faces.push_back({a, d, c});
    }
  return stem;
}

core::TriangleMesh MakeSphereBar() {
  core::TriangleMesh bar = MakeBox(Eigen::Vector3f(-kBarLengthMm / 2, -kBarWidthMm / 2, 0),
                                   Eigen::Vector3f(kBarLengthMm / 2, kBarWidthMm / 2, kBarHeightMm), 2.0f, kBarGrey);
  for (const Eigen::Vector3d& c : BuiltinArtifactTruth("sphere-bar").sphere_centers_mm) {
    Append(bar, MakeStem(c.x(), c.y(), kStemRadiusMm, kBarHeightMm, c.z()));
    // 180 rings: facets of 0.2 mm, whose flat faces lie at most 0.5 um inside the true sphere.
    Append(bar, MakeSphere(c.cast<float>(), float(kSphereDiameterMm / 2), 180, kMatteWhite));
  }
  return bar;
}

core::TriangleMesh MakeFlatPlate() {
  core::TriangleMesh plate = MakeBox(Eigen::Vector3f(-20, -20, 0), Eigen::Vector3f(20, 20, kPedestalMm), 4.0f, kBarGrey);
  Append(plate, MakeBox(Eigen::Vector3f(-kPlateLengthMm / 2, -kPlateWidthMm / 2, kPedestalMm),
                        Eigen::Vector3f(kPlateLengthMm / 2, kPlateWidthMm / 2, kPedestalMm + kPlateThicknessMm), 5.0f,
                        kMatteWhite));
  return plate;
}

nlohmann::json VectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

bool IsBuiltinArtifact(const std::string& name) { return name == "sphere-bar" || name == "flat-plate"; }

core::TriangleMesh MakeBuiltinArtifact(const std::string& name) {
  if (name == "sphere-bar") return MakeSphereBar();
  if (name == "flat-plate") return MakeFlatPlate();
  throw core::InputError("unknown built-in artifact '" + name + "' (expected sphere-bar or flat-plate)");
}

ArtifactTruth BuiltinArtifactTruth(const std::string& name) {
  ArtifactTruth truth;
  truth.name = name;
  if (name == "sphere-bar") {
    truth.sphere_centers_mm = {Eigen::Vector3d(-kSphereSpacingMm / 2, 0, kSphereCenterZMm),
                               Eigen::Vector3d(kSphereSpacingMm / 2, 0, kSphereCenterZMm)};
    truth.sphere_diameter_mm = kSphereDiameterMm;
  } else if (name == "flat-plate") {
    truth.plane_point_mm = Eigen::Vector3d(0, 0, kPedestalMm + kPlateThicknessMm);
  } else {
    throw core::InputError("unknown built-in artifact '" + name + "' (expected sphere-bar or flat-plate)");
  }
  return truth;
}

void WriteArtifactTruth(const std::string& path, const ArtifactTruth& truth) {
  nlohmann::json root{{"name", truth.name}, {"coordinates", "object (world_from_object of poses.json places it)"}};
  if (!truth.sphere_centers_mm.empty()) {
    nlohmann::json centers = nlohmann::json::array();
    for (const auto& c : truth.sphere_centers_mm) centers.push_back(VectorJson(c));
    root["sphere_centers_mm"] = centers;
    root["sphere_diameter_mm"] = truth.sphere_diameter_mm;
    root["center_distance_mm"] = (truth.sphere_centers_mm[1] - truth.sphere_centers_mm[0]).norm();
  } else {
    root["plane_point_mm"] = VectorJson(truth.plane_point_mm);
    root["plane_normal"] = VectorJson(truth.plane_normal);
    root["flatness_mm"] = 0.0;
  }
  core::WriteFileAtomically(path, root.dump(2) + "\n");
}

}  // namespace colorscan::hw::sim
