#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"

namespace colorscan::core {
namespace {

Calibration SampleCalibration() {
  Calibration cal;
  cal.camera.width_px = 1280;
  cal.camera.height_px = 1024;
  cal.camera.fx_px = 3018.9;
  cal.camera.fy_px = 3017.5;
  cal.camera.cx_px = 645.5;
  cal.camera.cy_px = 508.0;
  cal.camera.distortion = {-0.12, 0.09, 0.0004, -0.0003, 0.001};
  cal.camera_from_world.linear() = Eigen::AngleAxisd(2.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  cal.camera_from_world.translation() = Eigen::Vector3d(3, -4, 420);
  cal.camera_rms_px = 0.08;
  cal.laser.first_step = 10;
  cal.laser.planes = {Eigen::Vector4d(0.6, 0.8, 0, -12.5), Eigen::Vector4d(0, 0.6, 0.8, 3)};
  cal.laser.rms_mm = 0.01;
  RotatingPlaneModel model;
  model.axis_point_mm = {300, 100, 200};
  model.axis_dir = {0, 0, 1};
  model.plane_at_zero = {1, 0, 0, -300};
  model.step_deg = 0.05625;
  model.first_step = 10;
  cal.laser.rotating = model;
  cal.color.black_dn = 4;
  cal.color.white_dn = {222, 226, 218};
  return cal;
}

TEST(CalibrationFile, RoundTripKeepsCameraPoseLaserAndColor) {
  const Calibration in = SampleCalibration();
  const Calibration out = ParseCalibration(CalibrationToJson(in), "test");
  EXPECT_EQ(out.camera.width_px, 1280);
  EXPECT_DOUBLE_EQ(out.camera.fx_px, in.camera.fx_px);
  EXPECT_EQ(out.camera.distortion, in.camera.distortion);
  // The pose is stored only through M = K [R | t]; it must come back exactly.
  EXPECT_LT((out.camera_from_world.matrix() - in.camera_from_world.matrix()).norm(), 1e-9);
  ASSERT_EQ(out.laser.planes.size(), 2u);
  EXPECT_EQ(out.laser.planes[1], in.laser.planes[1]);
  EXPECT_EQ(out.laser.first_step, 10);
  ASSERT_TRUE(out.laser.rotating.has_value());
  EXPECT_DOUBLE_EQ(out.laser.rotating->step_deg, 0.05625);
  EXPECT_EQ(out.color.white_dn, in.color.white_dn);
}

std::string Mutated(const std::function<void(nlohmann::json&)>& change) {
  nlohmann::json j = nlohmann::json::parse(CalibrationToJson(SampleCalibration()));
  change(j);
  return j.dump();
}

void ExpectRefusedNaming(const std::string& text, const std::string& field) {
  try {
    ParseCalibration(text, "cal.json");
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cal.json"), std::string::npos) << e.what();
  }
}

TEST(CalibrationFile, BadOrMissingFieldsAreNamed) {
  ExpectRefusedNaming("{not json", "invalid JSON");
  ExpectRefusedNaming(Mutated([](auto& j) { j["format"] = "something"; }), "format");
  ExpectRefusedNaming(Mutated([](auto& j) { j["version"] = 4; }), "version");
  ExpectRefusedNaming(Mutated([](auto& j) { j["camera"].erase("K"); }), "camera.K");
  ExpectRefusedNaming(Mutated([](auto& j) { j["camera"]["K"][0][0] = -5; }), "camera.K");
  ExpectRefusedNaming(Mutated([](auto& j) { j["camera"]["distortion"] = {1, 2}; }), "camera.distortion");
  ExpectRefusedNaming(Mutated([](auto& j) { j["camera"]["image_size"] = {0, 1024}; }), "camera.image_size");
  ExpectRefusedNaming(Mutated([](auto& j) { j["laser"]["planes"][1] = {1, 1, 1, 0}; }), "laser.planes[1]");
  ExpectRefusedNaming(Mutated([](auto& j) { j["laser"]["model"] = "wobbly"; }), "laser.model");
  ExpectRefusedNaming(Mutated([](auto& j) { j["laser"].erase("rms_mm"); }), "laser.rms_mm");
}

TEST(CalibrationFile, UnknownExtraFieldsAreAllowed) {
  const std::string text = Mutated([](auto& j) { j["written_by"] = "another tool"; j["camera"]["serial"] = "X1"; });
  EXPECT_EQ(ParseCalibration(text, "cal.json").camera.width_px, 1280);
}

// Version 2: the rotating model's microstep correction and the filter glass shift.
Calibration WithBothNewFields() {
  Calibration cal;
  cal.camera.width_px = 1280, cal.camera.height_px = 1024;
  cal.camera.fx_px = cal.camera.fy_px = 3000, cal.camera.cx_px = 640, cal.camera.cy_px = 512;
  RotatingPlaneModel m;
  m.axis_dir = {0, 0, 1};
  m.plane_at_zero = {1, 0, 0, -300};
  m.axis_point_mm = {300, 100, 200};
  m.step_deg = 0.05625;
  m.microsteps_per_full_step = 16;
  m.microstep_terms_deg = {0.006, -0.004, 0.002, 0.001, 0.012, 0.011, -0.005, 0.003};
  cal.laser.rotating = m;
  cal.filter_shift_px = {1.95, 1.13};
  return cal;
}

TEST(CalibrationFile, MicrostepCorrectionAndFilterShiftRoundTripInAVersion2File) {
  const Calibration in = WithBothNewFields();
  const std::string text = CalibrationToJson(in);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["filter_shift_px"][0], 1.95);
  const Calibration out = ParseCalibration(text, "cal.json");
  EXPECT_EQ(out.filter_shift_px, in.filter_shift_px);
  ASSERT_TRUE(out.laser.rotating.has_value());
  EXPECT_EQ(out.laser.rotating->microsteps_per_full_step, 16);
  EXPECT_EQ(out.laser.rotating->microstep_terms_deg, in.laser.rotating->microstep_terms_deg);
  // Without the new fields the file stays version 1, which older colorscans read.
  Calibration plain = in;
  plain.filter_shift_px.setZero();
  plain.laser.rotating->microsteps_per_full_step = 0;
  EXPECT_EQ(nlohmann::json::parse(CalibrationToJson(plain))["version"], 1);
}

TEST(CalibrationFile, BadVersion2FieldsAreNamed) {
  nlohmann::json j = nlohmann::json::parse(CalibrationToJson(WithBothNewFields()));
  auto with = [&](const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json copy = j;
    change(copy);
    return copy.dump();
  };
  ExpectRefusedNaming(with([](auto& c) { c["version"] = 1; }), "version");  // a version-1 reader would ignore them
  ExpectRefusedNaming(with([](auto& c) { c["filter_shift_px"] = {99, 0}; }), "filter_shift_px[0]");
  ExpectRefusedNaming(with([](auto& c) { c["filter_shift_px"] = "left"; }), "filter_shift_px");
  ExpectRefusedNaming(with([](auto& c) { c["laser"]["rotating"]["microstep_correction"]["terms_deg"] = {0, 1}; }),
                      "laser.rotating.microstep_correction.terms_deg");
  ExpectRefusedNaming(with([](auto& c) { c["laser"]["rotating"]["microstep_correction"]["terms_deg"][3] = 5; }),
                      "laser.rotating.microstep_correction.terms_deg[3]");
  ExpectRefusedNaming(with([](auto& c) { c["laser"]["rotating"]["microstep_correction"]["microsteps_per_full_step"] = 1; }),
                      "laser.rotating.microstep_correction.microsteps_per_full_step");
}

}  // namespace
}  // namespace colorscan::core
