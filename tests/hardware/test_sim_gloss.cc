// Gloss in the simulated renderer (hardware/sim/sim_gloss.h): the highlight sits where the
// half-vector geometry puts it, the light it adds is the normalized lobe's, and a glossy plate's
// laser line (bright, saturating where the mirror geometry lines up) is still triangulated
// within the scan floor of sim:ideal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/calibration/color_chart.h"
#include "core/camera/camera_model.h"
#include "core/evaluation/mesh_distance.h"
#include "core/pipeline/frame_pipeline.h"
#include "hardware/rig.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/ray_scene.h"
#include "hardware/sim/sim_renderer.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

using hw::OpenRig;

constexpr Gloss kLacquer{0.06f, 300.f};  // the dark vase's lacquer (builtin_objects.h)

SimRigConfig ExactIdealRig() {
  SimRigConfig rig = SimRigByName("sim:ideal");
  rig.camera.bayer = false;  // one response for every site
  rig.camera.noise = false;
  return rig;
}

Eigen::Vector3d CameraCenter(const core::Calibration& truth) { return truth.camera_from_world.inverse().translation(); }

// The point of a sphere whose normal is the half-vector between the directions to `light` and
// to the camera (fixed-point iteration: the directions change slowly with the point).
Eigen::Vector3d MirrorPointOnSphere(const Eigen::Vector3d& center, double radius, const Eigen::Vector3d& light,
                                    const Eigen::Vector3d& camera) {
  Eigen::Vector3d normal = (camera - center).normalized();
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d x = center + radius * normal;
    normal = ((light - x).normalized() + (camera - x).normalized()).normalized();
  }
  return center + radius * normal;
}

Eigen::Vector2d Project(const core::Calibration& truth, const Eigen::Vector3d& x_world) {
  return core::ProjectToPixel(truth.camera, truth.camera_from_world * x_world);
}

std::vector<float> ColorSignal(SimRenderer& renderer, const Eigen::Vector3d& center, double radius,
                               core::Rgb8 color, const Gloss& gloss) {
  RayScene scene;
  const int sphere = scene.AddSphere(center, radius, color);
  scene.SetUniformGloss(sphere, gloss);
  scene.Commit();
  renderer.PrepareView(scene);
  return renderer.ExpectedSignal(Lighting{});
}

// The colour picture of a dark glossy sphere: its brightest pixel is the image of the point whose
// normal bisects the directions to the rig's lamp and to the camera; after the sphere moves (a
// new view, a new ambient cache) the highlight moves to the new mirror point.
TEST(Gloss, HighlightSitsWhereTheHalfVectorPutsItOnASphere) {
  const SimRigConfig rig = ExactIdealRig();
  const core::Calibration truth = rig.TrueCalibration();
  const Eigen::Vector3d lamp = RigLampPosition(truth), camera = CameraCenter(truth);
  SimRenderer renderer(rig, truth);
  const double radius = 25;
  for (const Eigen::Vector3d& center : {Eigen::Vector3d(45, 45, 50), Eigen::Vector3d(20, 70, 35)}) {
    const std::vector<float> signal = ColorSignal(renderer, center, radius, {40, 40, 40}, kLacquer);
    const auto brightest = std::max_element(signal.begin(), signal.end()) - signal.begin();
    const Eigen::Vector2d found(double(brightest % rig.camera.width_px), double(brightest / rig.camera.width_px));
    const Eigen::Vector2d expected = Project(truth, MirrorPointOnSphere(center, radius, lamp, camera));
    std::printf("highlight at (%.1f, %.1f) px, half-vector point at (%.2f, %.2f) px\n", found.x(), found.y(),
                expected.x(), expected.y());
    EXPECT_LT((found - expected).norm(), 1.5) << "sphere at " << center.transpose();
    // A matt sphere of the same colour has no highlight: uniform light, the same value everywhere.
    const std::vector<float> matt = ColorSignal(renderer, center, radius, {40, 40, 40}, Gloss{});
    EXPECT_NEAR(matt[brightest], matt[std::size_t(std::lround(Project(truth, center).y())) * rig.camera.width_px +
                                      std::size_t(std::lround(Project(truth, center).x()))], 1e-4);
    EXPECT_GT(signal[brightest], 5 * matt[brightest]);
  }
}

// Away from the lamp's lobe, the glossy sphere returns (1 - k_s) of the matt one's light plus k_s
// of the uniform surround's share of a white surface's (the normalized lobe under uniform light).
TEST(Gloss, TheLobeAddsTheNormalizedShareOfTheSurround) {
  const SimRigConfig rig = ExactIdealRig();
  const core::Calibration truth = rig.TrueCalibration();
  SimRenderer renderer(rig, truth);
  const Eigen::Vector3d center(45, 45, 50);
  const std::vector<float> glossy = ColorSignal(renderer, center, 25, {40, 40, 40}, kLacquer);
  const std::vector<float> matt = ColorSignal(renderer, center, 25, {40, 40, 40}, Gloss{});
  const std::vector<float> white = ColorSignal(renderer, center, 25, {255, 255, 255}, Gloss{});
  const std::size_t on_sphere = std::size_t(std::lround(Project(truth, center).y())) * rig.camera.width_px +
                                std::size_t(std::lround(Project(truth, center).x()));
  double least_added = 1e9;
  for (std::size_t i = 0; i < glossy.size(); ++i)
    if (white[i] > 0.5 * white[on_sphere]) least_added = std::min(least_added, double(glossy[i] - (1 - kLacquer.specular) * matt[i]));
  EXPECT_NEAR(least_added, kLacquer.specular * (1 - kLampShare) * white[on_sphere], 0.01 * least_added);
}

// The step whose true plane passes nearest `point`.
int StepThrough(const SimRigConfig& rig, const core::Calibration& truth, const Eigen::Vector3d& point) {
  int best = rig.stepper.first_step;
  double best_distance = 1e9;
  for (int step = rig.stepper.first_step; step < rig.stepper.first_step + rig.stepper.step_count; ++step) {
    const Eigen::Vector4d plane = *truth.laser.PlaneAtStep(step);
    const double distance = std::abs(plane.head<3>().dot(point) + plane[3]);
    if (distance < best_distance) best_distance = distance, best = step;
  }
  return best;
}

// A 60 mm square plate centred on `center_mm`, facing along `normal`.
core::TriangleMesh Plate(const Eigen::Vector3d& center_mm, const Eigen::Vector3d& normal, core::Rgb8 color) {
  const Eigen::Vector3d a = normal.cross(Eigen::Vector3d::UnitZ()).normalized(), b = normal.cross(a).normalized();
  const Eigen::Vector3d corner = center_mm - 30 * a - 30 * b;
  // (The renderer turns every normal toward the camera, so the faces' winding does not matter.)
  return MakeRectangle(corner.cast<float>(), (60 * a).cast<float>(), (60 * b).cast<float>(), 60, 60, color);
}

// The half-vector between the directions to the laser's emitter and to the camera at `point`.
Eigen::Vector3d LaserHalfVector(const core::Calibration& truth, const Eigen::Vector3d& point) {
  const Eigen::Vector3d to_emitter = (truth.laser.rotating->axis_point_mm - point).normalized();
  return (to_emitter + (CameraCenter(truth) - point).normalized()).normalized();
}

// The laser picture of a glossy dark plate turned into the mirror geometry: at every pixel of the
// line, glossy over matt is ((1 - k_s) a + k_s (m + 8) / 8 (n.h)^m) / a, with h the half-vector
// between the directions to the emitter and to the camera at the pixel's surface point.
TEST(Gloss, LaserLineFollowsTheLobeOfEmitterAndCamera) {
  const SimRigConfig rig = ExactIdealRig();
  const core::Calibration truth = rig.TrueCalibration();
  const Eigen::Vector3d center(45, 45, 50), normal = LaserHalfVector(truth, center);
  const core::Rgb8 dark{40, 40, 40};
  const double albedo = core::SrgbToLinear01(40);
  SimRenderer renderer(rig, truth);
  const Lighting laser{true, StepThrough(rig, truth, center), false, 1.0};
  std::vector<float> signal[2];
  for (int glossy = 0; glossy < 2; ++glossy) {
    RayScene scene;
    const int plate = scene.AddMesh(Plate(center, normal, dark));
    if (glossy) scene.SetUniformGloss(plate, kLacquer);
    scene.Commit();
    renderer.PrepareView(scene);
    const std::vector<float> ambient = renderer.ExpectedSignal(Lighting{});
    signal[glossy] = renderer.ExpectedSignal(laser);
    for (std::size_t i = 0; i < ambient.size(); ++i) signal[glossy][i] -= ambient[i];
  }
  int compared = 0;
  double largest_ratio = 0;
  for (int v = 0; v < rig.camera.height_px; ++v)
    for (int u = 0; u < rig.camera.width_px; ++u) {
      const std::size_t i = std::size_t(v) * rig.camera.width_px + u;
      Eigen::Vector3d x;
      if (signal[0][i] < 0.5 || !renderer.SurfacePoint(u, v, &x)) continue;  // off the line
      const double n_dot_h = std::abs(normal.dot(LaserHalfVector(truth, x)));
      const double expected = ((1 - kLacquer.specular) * albedo +
                               kLacquer.specular * (kLacquer.shininess + 8) / 8 * std::pow(n_dot_h, kLacquer.shininess)) / albedo;
      EXPECT_NEAR(signal[1][i] / signal[0][i], expected, 1e-3 * expected) << "pixel " << u << ", " << v;
      largest_ratio = std::max(largest_ratio, double(signal[1][i] / signal[0][i]));
      ++compared;
    }
  EXPECT_GT(compared, 500);
  EXPECT_GT(largest_ratio, 30);  // the highlight is there: the lacquer's lobe over its 2 % albedo
}

// A quarter sweep of a glossy dark plate in the mirror geometry on sim:ideal (noise on), true
// calibration: the line saturates the sensor where the lobe lines up, and the points still lie
// within the 0.05 mm RMS scan floor of sim:ideal (issue 3) of the true plate, as many as a white
// matt plate gives.
struct PlateScan { double rms_mm = 0; std::size_t points = 0; int saturated_pixels = 0; };

PlateScan ScanPlate(core::Rgb8 color, const Gloss& gloss) {
  SimRigConfig rig = SimRigByName("sim:ideal");
  rig.support = false;
  const core::Calibration truth = rig.TrueCalibration();
  const Eigen::Vector3d look_at(rig.camera.look_at_mm[0], rig.camera.look_at_mm[1], rig.camera.look_at_mm[2]);
  const Eigen::Vector3d normal = LaserHalfVector(truth, look_at);
  SimWorld world(rig, Plate(Eigen::Vector3d::Zero(), normal, color), 1);
  if (gloss.specular > 0) world.SetObjectGloss(std::vector<Gloss>(world.object().vertices_mm.size(), gloss));
  world.PlaceObjectForFrame(0);
  world.SetFilterClosed(true);
  core::FramePipeline pipeline(world.true_calibration(), rig.stepper.first_step, rig.stepper.step_count, {});
  PlateScan scan;
  for (int step = rig.stepper.first_step; step < rig.stepper.first_step + rig.stepper.step_count; step += 4) {
    world.SetLaserStep(step);
    world.SetLaserOn(true);
    const core::Image8 picture = world.TakePicture(rig.camera.exposure_us);
    world.SetLaserOn(false);
    for (int v = 0; v < picture.height; ++v)
      for (int u = 0; u < picture.width; ++u) scan.saturated_pixels += picture.row(v)[u] == 255;
    pipeline.AddLaserPicture(step, picture, world.pixel_format());
  }
  const core::PointCloud cloud = pipeline.frame().ToPointCloud();
  scan.points = cloud.size();
  scan.rms_mm = core::MeasureSurfaceAccuracy(cloud, world.ObjectInWorld(0)).surface_rms_mm;
  return scan;
}

TEST(Gloss, GlossyPlatesLaserLineIsTriangulatedWithinTheFloor) {
  const PlateScan glossy = ScanPlate({40, 40, 40}, kLacquer), matt = ScanPlate({220, 220, 220}, Gloss{});
  std::printf("glossy dark plate: %zu points, RMS %.4f mm, %d saturated pixels; white matt plate: %zu points, RMS %.4f mm\n",
              glossy.points, glossy.rms_mm, glossy.saturated_pixels, matt.points, matt.rms_mm);
  EXPECT_GT(glossy.saturated_pixels, 1000);
  EXPECT_LE(glossy.rms_mm, 0.05);
  EXPECT_GT(double(glossy.points), 0.9 * double(matt.points));
}

// The dark vase's lacquer is glossy and its glaze matt; the other objects are matt.
TEST(Gloss, TheDarkVasesDarkAreasAreShiny) {
  const core::TriangleMesh vase = MakeDarkVase();
  const std::vector<Gloss> gloss = BuiltinObjectGloss("dark-vase", vase);
  ASSERT_EQ(gloss.size(), vase.vertices_mm.size());
  std::size_t shiny = 0, shiny_and_dark = 0;
  for (std::size_t i = 0; i < gloss.size(); ++i) {
    if (gloss[i].specular < 0.05f) continue;
    ++shiny;
    const core::Rgb8 c = vase.colors[i];
    shiny_and_dark += std::max({c[0], c[1], c[2]}) < 100;
  }
  EXPECT_GT(double(shiny), 0.35 * double(gloss.size()));
  EXPECT_GT(double(shiny_and_dark), 0.9 * double(shiny));  // the lacquer's few gold flecks are brighter
  EXPECT_TRUE(BuiltinObjectGloss("figurine", MakeFigurine()).empty());
  // The rig scanning the built-in vase renders it with that gloss.
  EXPECT_EQ(OpenRig("sim:dark-vase").simulation->object_gloss().size(), vase.vertices_mm.size());
}

}  // namespace
}  // namespace colorscan::hw::sim
