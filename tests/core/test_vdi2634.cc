// The VDI/VDE 2634-2 figures and the artifact file on synthetic points with known answers.
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "core/evaluation/artifact.h"
#include "core/evaluation/vdi2634.h"

namespace colorscan::core {
namespace {

using Points = std::vector<Eigen::Vector3d>;

// Points on the upper cap of a sphere (polar angle up to 110 degrees), each pushed out radially
// by noise_mm times a uniform number in [-1, 1].
void AddSphereCap(Points& points, const Eigen::Vector3d& center, double radius, double noise_mm, int count,
                  unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1), cos_theta(std::cos(110 * M_PI / 180), 1), phi(0, 2 * M_PI);
  for (int i = 0; i < count; ++i) {
    const double c = cos_theta(random), s = std::sqrt(1 - c * c), p = phi(random);
    const Eigen::Vector3d direction(s * std::cos(p), s * std::sin(p), c);
    points.push_back(center + (radius + noise_mm * unit(random)) * direction);
  }
}

// A square of the plane z = height, side_mm wide around (x0, y0), on a grid of pitch_mm.
void AddFloor(Points& points, double x0, double y0, double height, double side_mm, double pitch_mm) {
  for (double x = -side_mm / 2; x <= side_mm / 2; x += pitch_mm)
    for (double y = -side_mm / 2; y <= side_mm / 2; y += pitch_mm) points.emplace_back(x0 + x, y0 + y, height);
}

CheckArtifact Bar(double diameter_mm, double distance_mm) {
  CheckArtifact bar;
  bar.type = CheckArtifact::Type::kSphereBar;
  bar.name = "test bar";
  bar.sphere_diameters_mm = {diameter_mm, diameter_mm};
  bar.center_distance_mm = distance_mm;
  return bar;
}

TEST(Vdi2634, SphereBarFiguresAmongFloorPoints) {
  // True spheres of 25.2 mm, 90.3 mm apart; the certificate says 25 and 90: PS = +0.2, SD = +0.3.
  Points points;
  const Eigen::Vector3d a(10, 20, 40), b = a + Eigen::Vector3d(90.3, 0, 0);
  AddSphereCap(points, a, 12.6, 0.0, 3000, 1);
  AddSphereCap(points, b, 12.6, 0.0, 3000, 2);
  AddFloor(points, 55, 20, 0, 160, 0.8);  // 40 000 points of a table beneath: 87 % of the cloud
  // Two radial offsets of known size on sphere a: its PF is their range, 0.05 + 0.03.
  points[0] = a + (12.6 + 0.05) * (points[0] - a).normalized();
  points[1] = a + (12.6 - 0.03) * (points[1] - a).normalized();
  CheckFitOptions options;
  options.outlier_share = 0;  // keep the two offsets
  const SphereBarFigures f = MeasureSphereBar(points, Bar(25, 90), options);
  EXPECT_NEAR(f.spacing_error_mm, 0.3, 1e-4);
  for (const auto& s : f.spheres) {
    EXPECT_NEAR(s.size_error_mm, 0.2, 1e-4);
    EXPECT_EQ(s.points_used, 3000u);
    EXPECT_EQ(s.points_removed, 0u);
  }
  const bool a_first = (f.spheres[0].fit.center_mm - a).norm() < 1e-3;
  EXPECT_TRUE(a_first || (f.spheres[1].fit.center_mm - a).norm() < 1e-3);
  EXPECT_NEAR(f.spheres[a_first ? 0 : 1].form_error_mm, 0.08, 1e-3);
  EXPECT_NEAR(f.spheres[a_first ? 1 : 0].form_error_mm, 0.0, 1e-6);
}

TEST(Vdi2634, TheOutlierAllowanceRemovesThreeInAThousand) {
  Points points;
  const Eigen::Vector3d center(0, 0, 30);
  AddSphereCap(points, center, 12.5, 0.01, 1000, 3);
  for (int i = 0; i < 3; ++i) points[i] = center + 12.9 * (points[i] - center).normalized();  // +0.4 mm spikes
  AddSphereCap(points, center + Eigen::Vector3d(0, 60, 0), 12.5, 0.01, 1000, 4);
  CheckFitOptions keep_all;
  keep_all.outlier_share = 0;
  const SphereBarFigures raw = MeasureSphereBar(points, Bar(25, 60), keep_all);
  const SphereBarFigures allowed = MeasureSphereBar(points, Bar(25, 60));
  const auto spiked = [&](const SphereBarFigures& f) { return f.spheres[f.spheres[0].fit.center_mm.y() < 30 ? 0 : 1]; };
  EXPECT_GT(spiked(raw).form_error_mm, 0.4);             // the spikes set the range
  EXPECT_EQ(spiked(allowed).points_removed, 3u);        // floor(0.003 * 1000)
  // What is left: the +-0.01 mm noise (a range of 0.02) seen from a fit a few um off the truth.
  EXPECT_LE(spiked(allowed).form_error_mm, 0.025);
}

TEST(Vdi2634, FlatnessIsTheRangeAboutTheBestPlane) {
  // A tilted plane with a ridge line 0.06 mm high through its middle: the range about the fitted
  // plane is 0.06. One edge line sinks 0.4 mm (as a laser line falling off an edge does): it
  // lies within the edge margin and is not the face's flatness.
  Points points;
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.1, 1).normalized();
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  for (double x = -40; x <= 40; x += 0.5)
    for (double y = -30; y <= 30; y += 0.5)
      points.push_back(Eigen::Vector3d(3, 4, 50) + x * u + y * v +
                       (std::abs(x) < 0.1 ? 0.06 : x > 39.9 ? -0.4 : 0.0) * normal);  // and a sunk edge
  AddFloor(points, 0, 0, 0, 60, 1.0);  // a parallel-ish surface 50 mm below: not the plate
  CheckArtifact plate;
  plate.type = CheckArtifact::Type::kFlatPlate;
  plate.name = "test plate";
  CheckFitOptions options;
  options.outlier_share = 0;
  options.edge_margin_mm = 2.2;  // between grid lines: |x| < 37.8, |y| < 27.8 stay
  const PlateFigures f = MeasureFlatPlate(points, plate, options);
  EXPECT_NEAR(f.flatness_error_mm, 0.06, 0.002);
  EXPECT_NEAR(std::abs(f.plane.head<3>().dot(normal)), 1.0, 1e-8);
  EXPECT_EQ(f.points_used, 151u * 111u);
  options.edge_margin_mm = 0;  // the whole face: the sunk edge sets the range
  EXPECT_NEAR(MeasureFlatPlate(points, plate, options).flatness_error_mm, 0.46, 0.01);
}

TEST(Vdi2634, ASphereThatIsNotThereIsNamed) {
  Points points;
  AddFloor(points, 0, 0, 0, 100, 1.0);
  AddSphereCap(points, Eigen::Vector3d(0, 0, 30), 12.5, 0.0, 2000, 5);
  try {
    MeasureSphereBar(points, Bar(25, 90));
    FAIL() << "one sphere measured as a bar";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("sphere 2 of the bar"), std::string::npos) << e.what();
  }
}

TEST(CheckArtifactFile, BuiltinsReadTheirCertificates) {
  const CheckArtifact bar = CheckArtifactByName("sphere-bar");
  EXPECT_EQ(bar.type, CheckArtifact::Type::kSphereBar);
  EXPECT_EQ(bar.sphere_diameters_mm, (std::vector<double>{25.0, 25.0}));
  EXPECT_EQ(bar.center_distance_mm, 90.0);
  // The acceptance limits belong to the rig (its check_limits), not to the artifact.
  EXPECT_FALSE(bar.mpe.sphere_spacing_mm.has_value());
  const CheckArtifact plate = CheckArtifactByName("flat-plate");
  EXPECT_EQ(plate.type, CheckArtifact::Type::kFlatPlate);
  EXPECT_FALSE(plate.mpe.flatness_mm.has_value());
}

TEST(CheckArtifactFile, AnArtifactMayStateItsOwnLimits) {
  const CheckArtifact plate = ParseCheckArtifact(
      R"({"format": "colorscan-artifact", "version": 1, "type": "flat-plate", "length_mm": 100, "width_mm": 80,
          "flatness_mm": 0.002, "mpe": {"flatness_mm": 0.07}})",
      "plate.json");
  ASSERT_TRUE(plate.mpe.flatness_mm.has_value());
  EXPECT_EQ(*plate.mpe.flatness_mm, 0.07);
  EXPECT_FALSE(plate.mpe.probing_form_mm.has_value());
}

void ExpectFieldNamed(const std::string& json, const std::string& field) {
  try {
    ParseCheckArtifact(json, "bar.json");
    FAIL() << "accepted: " << json;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bar.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(CheckArtifactFile, ABadFieldIsNamed) {
  const std::string head = R"({"format": "colorscan-artifact", "version": 1, "type": "sphere-bar", )";
  ExpectFieldNamed(head + R"("sphere_diameters_mm": [25], "center_distance_mm": 90})", "sphere_diameters_mm");
  ExpectFieldNamed(head + R"("sphere_diameters_mm": [25, 25], "center_distance_mm": 20})", "center_distance_mm");
  ExpectFieldNamed(head + R"("sphere_diameters_mm": [25, 25], "center_distance_mm": 90, "mpe": {"pf_mm": 1}})", "mpe");
  ExpectFieldNamed(R"({"format": "colorscan-artifact", "version": 2, "type": "sphere-bar"})", "version");
  ExpectFieldNamed(R"({"format": "colorscan-artifact", "version": 1, "type": "cube"})", "type");
  EXPECT_THROW(CheckArtifactByName("no-such-artifact.json"), InputError);
}

}  // namespace
}  // namespace colorscan::core
