#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/common/errors.h"
#include "core/laserline/laser_line.h"
#include "hardware/rig.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

TEST(SimRig, DefaultRigHasTheDocumentedGeometry) {
  // The nominal geometry: without the microstep errors (test_sim_effects.cc) the planes turn evenly.
  const SimRigConfig rig = SimRigByName("sim:ideal");
  const core::Calibration truth = rig.TrueCalibration();
  EXPECT_EQ(truth.camera.width_px, 1280);
  EXPECT_EQ(truth.camera.height_px, 1024);
  // 5.3 um pixels behind a 16 mm lens at 420 mm: 0.139 mm per pixel.
  EXPECT_NEAR(420.0 / truth.camera.fx_px, 0.139, 0.001);
  EXPECT_DOUBLE_EQ(rig.stepper.StepDeg(), 0.05625);
  EXPECT_EQ(rig.stepper.step_count, 390);
  // Triangulation angle at the scan centre about 25 degrees.
  const Eigen::Vector3d target(45, 45, 50);
  const Eigen::Vector3d camera = truth.camera_from_world.inverse().translation();
  const Eigen::Vector3d emitter = truth.laser.rotating->axis_point_mm;
  const double angle_deg = std::acos((camera - target).normalized().dot((emitter - target).normalized())) * 180 / M_PI;
  EXPECT_NEAR(angle_deg, 25.0, 1.5);
  // The middle plane of the sweep crosses the scan centre; neighbouring lines ~0.45 mm apart.
  const Eigen::Vector4d middle = *truth.laser.PlaneAtStep(195);
  EXPECT_NEAR(middle.head<3>().dot(target) + middle[3], 0.0, 1e-9);
  const Eigen::Vector4d next = *truth.laser.PlaneAtStep(196);
  EXPECT_NEAR(std::abs(next.head<3>().dot(target) + next[3]), 0.45, 0.03);
}

std::string DefaultJsonWith(const std::function<void(nlohmann::json&)>& change) {
  nlohmann::json j = {{"format", "colorscan-rig"}, {"version", 1}, {"camera", {{"focal_mm", 16.0}}}};
  change(j);
  return j.dump();
}

void ExpectRefusedNaming(const std::string& text, const std::string& field) {
  try {
    ParseSimRig(text, "rig.json");
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(SimRig, RigFileFieldsAreValidatedByName) {
  EXPECT_EQ(ParseSimRig(DefaultJsonWith([](auto&) {}), "rig.json").camera.focal_mm, 16.0);
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j["camera"]["focal_mm"] = -3; }), "camera.focal_mm");
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j["camera"]["focal_mn"] = 16; }), "camera.focal_mn");
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j["camera"]["backend"] = "aravis"; }), "camera.backend");
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j["stepper"] = {{"step_count", 0}}; }), "stepper.step_count");
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j["laser"] = {{"line_sigma_mm", "wide"}}; }), "laser.line_sigma_mm");
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j.erase("format"); }), "format");
  ExpectRefusedNaming("{\"format\": ", "invalid JSON");
}

TEST(SimRig, TheBuiltInObjectIsChosenByTheRigSpecOrTheRigFile) {
  EXPECT_EQ(SimRigByName("sim").object, "figurine");
  EXPECT_EQ(SimRigByName("sim:pebble").object, "pebble");
  const SimRigConfig ideal_vase = SimRigByName("sim:ideal:dark-vase");
  EXPECT_EQ(ideal_vase.object, "dark-vase");
  EXPECT_EQ(ideal_vase.name, "sim-ideal");
  EXPECT_THROW(SimRigByName("sim:marble"), core::InputError);
  EXPECT_THROW(SimRigByName("sim:pebble:ideal"), core::InputError);
  EXPECT_EQ(ParseSimRig(DefaultJsonWith([](auto& j) { j["scene"]["object"] = "pebble"; }), "rig.json").object, "pebble");
  ExpectRefusedNaming(DefaultJsonWith([](auto& j) { j["scene"]["object"] = "cube"; }), "scene.object");
  EXPECT_THROW(MakeBuiltinObject("cube"), core::InputError);
}

// safety.watchdog_ms (sim_rig_config.h): the safety default unless the rig file or the spec
// (sim:watchdog_ms=N) lengthens it, and what the opened rig's scan then uses.
TEST(SimRig, TheWatchdogTimeoutIsTheSafetyDefaultUnlessTheRigFileOrTheSpecSetsIt) {
  using std::chrono::milliseconds;
  EXPECT_EQ(SimRigByName("sim").watchdog_ms, 2000);
  const auto with_safety = [](nlohmann::json safety) {
    return DefaultJsonWith([&](auto& j) { j["safety"] = safety; });
  };
  EXPECT_EQ(ParseSimRig(with_safety({{"watchdog_ms", 45000}}), "rig.json").watchdog_ms, 45000);
  ExpectRefusedNaming(with_safety({{"watchdog_ms", 50}}), "safety.watchdog_ms");
  ExpectRefusedNaming(with_safety({{"watchdog_ms", 700000}}), "safety.watchdog_ms");
  ExpectRefusedNaming(with_safety({{"watchdog_ms", "slow"}}), "safety.watchdog_ms");
  ExpectRefusedNaming(with_safety({{"watchdog_s", 3}}), "safety.watchdog_s");

  EXPECT_EQ(OpenRig("sim").watchdog_timeout, milliseconds(2000));
  EXPECT_EQ(OpenRig("sim:ideal:watchdog_ms=30000").watchdog_timeout, milliseconds(30000));
  const auto path = (std::filesystem::temp_directory_path() /
                     ("colorscan_watchdog_rig_" + std::to_string(::getpid()) + ".json")).string();
  std::ofstream(path) << with_safety({{"watchdog_ms", 45000}});
  const milliseconds from_file = OpenRig(path).watchdog_timeout;
  std::filesystem::remove(path);
  EXPECT_EQ(from_file, milliseconds(45000));
}

TEST(SimRig, OpenRigRefusesUnknownSpecs) {
  EXPECT_THROW(OpenRig("simulator"), core::InputError);
  EXPECT_THROW(OpenRig("sim:turbo"), core::InputError);
  EXPECT_THROW(OpenRig("/nonexistent/rig.json"), core::InputError);
}

TEST(SimWorld, ObjectRestsOnTheSupportAndIsTurnedAndFlippedBetweenFrames) {
  SimWorld world(DefaultSimRig(), MakeFigurine(), 1);
  int flipped = 0;
  for (int frame = 0; frame < 16; ++frame) {
    const core::TriangleMesh mesh = world.ObjectInWorld(frame);
    float lowest = 1e9f;
    for (const auto& v : mesh.vertices_mm) lowest = std::min(lowest, v.z());
    EXPECT_NEAR(lowest, 0.0f, 1e-3f) << "frame " << frame;  // on the plinth's top
    const Eigen::Matrix3d r = world.WorldFromObject(frame).linear();
    flipped += r(2, 2) < 0;  // the object's up axis points down
    if (frame > 0) {
      const double turn = Eigen::AngleAxisd(world.WorldFromObject(frame - 1).linear().transpose() * r).angle();
      EXPECT_GT(turn, 10 * M_PI / 180) << "frame " << frame;
    }
  }
  EXPECT_GE(flipped, 3);
  EXPECT_LE(flipped, 10);
}

TEST(SimWorld, TheLaserLineAppearsOnlyWhileTheLaserIsOn) {
  // sim:ideal: the 500 rows were set without speckle (on sim its grains leave 479 at this step).
  Rig rig = OpenRig("sim:ideal");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(195);
  rig.laser->SetOn(false);
  const Picture off = rig.camera->Grab(std::chrono::milliseconds(1000));
  rig.laser->SetOn(true);
  const Picture on = rig.camera->Grab(std::chrono::milliseconds(1000));
  rig.laser->SetOn(false);
  EXPECT_EQ(off.format, core::PixelFormat::kBayerRG8);
  EXPECT_LT(core::ExtractLaserLine(off.image, off.format).size(), 5u);
  EXPECT_GT(core::ExtractLaserLine(on.image, on.format).size(), 500u);
  EXPECT_EQ(on.frame_id, off.frame_id + 1);
}

TEST(SimWorld, GroundTruthFilesAreWritten) {
  const auto dir = std::filesystem::temp_directory_path() / ("colorscan_gt_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SimWorld world(DefaultSimRig(), MakeSphere({0, 0, 0}, 30, 40, {200, 100, 50}), 3);
  world.WriteGroundTruth(dir.string(), 4);
  for (const char* name : {"calibration.json", "object.ply", "support.ply", "poses.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  const auto poses = nlohmann::json::parse(std::ifstream(dir / "poses.json"));
  EXPECT_EQ(poses["frames"].size(), 4u);
  // Frame 0 is the model frame.
  EXPECT_DOUBLE_EQ(poses["frames"][0]["model_from_frame"][0][0].get<double>(), 1.0);
  std::filesystem::remove_all(dir);
}

TEST(SimWorld, ObjectsOfImplausibleSizeAreRefused) {
  const auto path = (std::filesystem::temp_directory_path() / ("colorscan_huge_" + std::to_string(::getpid()) + ".ply")).string();
  {
    std::ofstream out(path);
    out << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1000 0 0\n0 1000 0\n3 0 1 2\n";
  }
  try {
    LoadObjectMesh(path);
    ADD_FAILURE() << "a 1 m object was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mm across"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace colorscan::hw::sim
