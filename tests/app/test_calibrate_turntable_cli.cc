// `colorscan-cli calibrate turntable` as a service engineer meets it (docs/calibration.md,
// "Turntable axis"): on sim:turntable with its noise and the drive's angle errors, the axis it
// writes lies within the floors of the simulator's truth (ground_truth/turntable.json of
// a one-frame scan, read here with nlohmann-json, not with our calibration reader); bad input is
// exit 2 with a message naming what is wrong, and the --out file is left as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/calibration/calibration_file.h"
#include "hardware/sim/sim_rig_config.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;

class CalibrateTurntableCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = colorscan::testing::MakeTestFolder("colorscan_ttcli"); }
  void TearDown() override { fs::remove_all(dir_); }

  colorscan::testing::CliRun Run(const std::string& arguments) const {
    return colorscan::testing::RunCli(dir_, arguments);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // A one-frame scan of sim:turntable (every 64th laser step: only its ground truth is used):
  // the true camera calibration and the true turntable in ground_truth/.
  void ScanForTheTruth() const {
    const auto run = Run("scan --rig sim:turntable --frames 1 --stride 64 --quiet --out " + Path("P"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    ASSERT_TRUE(fs::exists(Path("P/ground_truth/turntable.json")));
  }
  fs::path dir_;
};

Eigen::Vector3d Vector(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

// The floors of docs/calibration.md (TurntableScan in test_turntable.cc asserts the same through
// the library): direction within 0.01 degrees, the axis within 0.05 mm across its direction, the
// angle per step within 0.01 %. Seed 1, 5 views about step 0 and the same 5 a turn later.
TEST_F(CalibrateTurntableCli, WritesTheAxisWithinItsFloorsOfTheTruth) {
  ScanForTheTruth();
  const auto run = Run("calibrate turntable --rig sim:turntable --calibration " + Path("P/ground_truth/calibration.json") +
                       " --quiet --out " + Path("cal_tt.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote the calibration with the turntable axis to"), std::string::npos) << run.out;
  const nlohmann::json truth = nlohmann::json::parse(colorscan::testing::ReadText(Path("P/ground_truth/turntable.json")));
  const nlohmann::json written = nlohmann::json::parse(colorscan::testing::ReadText(Path("cal_tt.json")));
  ASSERT_TRUE(written.contains("turntable")) << written.dump();
  const nlohmann::json& axis = written["turntable"];
  const Eigen::Vector3d true_dir = Vector(truth["axis_dir"]).normalized();
  const Eigen::Vector3d point_error = Vector(axis["axis_point_mm"]) - Vector(truth["axis_point_mm"]);
  const double across_mm = (point_error - point_error.dot(true_dir) * true_dir).norm();
  const double true_deg_per_step = truth["deg_per_step"].get<double>();
  EXPECT_LT(AngleBetweenDeg(Vector(axis["axis_dir"]), true_dir), 0.01);
  EXPECT_LT(across_mm, 0.05);
  EXPECT_LT(100 * std::abs(axis["deg_per_step"].get<double>() - true_deg_per_step) / true_deg_per_step, 0.01);
  EXPECT_EQ(axis["views"].get<int>(), 10);
  // The camera part is carried over from --calibration.
  const nlohmann::json given = nlohmann::json::parse(colorscan::testing::ReadText(Path("P/ground_truth/calibration.json")));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(written["camera"]["K"][r][c].get<double>(), given["camera"]["K"][r][c].get<double>(), 1e-9);
  EXPECT_EQ(written["camera"]["distortion"], given["camera"]["distortion"]);
}

TEST_F(CalibrateTurntableCli, BadInputIsNamedWithExit2AndTheOutputIsLeftAlone) {
  const std::string calibration = Path("true.json");
  colorscan::core::WriteCalibration(calibration, colorscan::hw::sim::SimRigByName("sim:turntable").TrueCalibration());
  const std::string out = Path("cal_tt.json");
  const std::string kept = "{\"an earlier file\": true}\n";
  std::ofstream(out) << kept;
  auto run = Run("calibrate turntable --rig sim --calibration " + calibration + " --quiet --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("no turntable"), std::string::npos) << run.err;
  run = Run("calibrate turntable --rig sim:turntable --calibration " + Path("missing.json") + " --quiet --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("missing.json"), std::string::npos) << run.err;
  run = Run("calibrate turntable --rig sim:turntable --calibration " + calibration + " --views 2 --quiet --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--views"), std::string::npos) << run.err;
  run = Run("calibrate turntable --rig sim:turntable --calibration " + calibration + " --target nosuch.json --quiet --out " + out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nosuch.json"), std::string::npos) << run.err;
  EXPECT_EQ(colorscan::testing::ReadText(out), kept);
}

}  // namespace
