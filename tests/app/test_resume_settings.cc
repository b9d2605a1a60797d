// `scan --resume` carries on with the settings the scan was started with (docs/project-format.md,
// version 3): the line method and the laser exposure control are kept in the project's plan,
// so a resumed frame is made exactly like the frames before it. On a simulated rig without noise
// and random effects (the same pictures every time) a frame scanned again by a resume must be
// the one the first run made: the same points of the same laser steps and rows, with the same
// colors, at the same places to 1e-6 mm (measured: they differ by under 1e-10 mm, float
// rounding of a process that did not scan frame 0 first). Scanned with the defaults (gaussian,
// fixed exposure) it is another frame: 20 points more and up to 0.67 mm apart.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/project/project.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "tests/app/cli_runner.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

class ResumeSettings : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = colorscan::testing::MakeTestFolder("colorscan_resume_settings");
    core::WriteFileAtomically(Path("quiet-rig.json"),
                              R"({"format": "colorscan-rig", "version": 1, "camera": {"noise": false},
                                  "effects": {"speckle": false, "microstep_error": false, "filter_shift": false}})");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // As if the scan had stopped after frame 0: frame 1 taken out of the manifest and the folder.
  static void ForgetTheLastFrame(const std::string& project) {
    ProjectManifest m = ReadManifest(project);
    fs::remove(project + "/" + m.frames.back().file);
    m.frames.pop_back();
    WriteManifest(project, m);
  }

  fs::path dir_;
};

// The same points (by laser step and row) with the same colors, each within 1e-6 mm.
bool SameFrame(const core::PointCloud& a, const core::PointCloud& b) {
  if (a.size() != b.size() || a.step != b.step || a.row != b.row) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if ((a.positions_mm[i] - b.positions_mm[i]).norm() > 1e-6f) return false;
    if (a.colors[i] != b.colors[i]) return false;
  }
  return true;
}

TEST_F(ResumeSettings, AResumedScanUsesTheStoredLineMethodAndLaserExposure) {
  const std::string project = Path("p");
  const colorscan::testing::CliRun scan = colorscan::testing::RunCli(
      dir_, "scan --rig " + Path("quiet-rig.json") + " --frames 2 --stride 16 --line-method steger --laser-exposure multi "
            "--laser-exposure-factors 1,3 --quiet --out " + project);
  ASSERT_EQ(scan.exit_code, 0) << scan.err;
  const ScanPlan plan = ReadManifest(project).plan;
  EXPECT_EQ(plan.line_method, "steger");
  EXPECT_EQ(plan.laser_exposure, "multi");
  EXPECT_EQ(plan.laser_exposure_factors, (std::vector<double>{1, 3}));
  const core::PointCloud first_run = core::ReadPly(project + "/frames/frame_001.ply");
  ASSERT_GT(first_run.size(), 1000u);

  // The same project once more, its plan set to the defaults: what a resume that forgot them did.
  const std::string defaults = Path("defaults");
  fs::copy(project, defaults, fs::copy_options::recursive);
  ProjectManifest m = ReadManifest(defaults);
  m.plan.line_method = "gaussian";
  m.plan.laser_exposure = "fixed";
  WriteManifest(defaults, m);

  ForgetTheLastFrame(project);
  ForgetTheLastFrame(defaults);
  for (const std::string& p : {project, defaults}) {
    const colorscan::testing::CliRun resumed = colorscan::testing::RunCli(dir_, "scan --resume " + p + " --quiet");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    ASSERT_EQ(ReadManifest(p).frames.size(), 2u);
  }
  EXPECT_TRUE(SameFrame(core::ReadPly(project + "/frames/frame_001.ply"), first_run))
      << "the resumed frame differs from the one the first run made with the same settings";
  EXPECT_FALSE(SameFrame(core::ReadPly(defaults + "/frames/frame_001.ply"), first_run))
      << "a resume with the default settings made the same frame: the test cannot tell them apart";
  EXPECT_EQ(ReadManifest(project).plan.line_method, "steger");  // the resume keeps the plan
}

// A plan naming a line method or exposure colorscan does not know is refused by name.
TEST_F(ResumeSettings, AnUnknownStoredMethodIsRefusedNamingTheField) {
  const auto expect_refused_naming = [this](const ScanPlan& plan, const std::string& field) {
    ProjectManifest m;
    m.rig = "sim";
    m.plan = plan;
    WriteManifest(dir_.string(), m);
    try {
      ReadManifest(dir_.string());
      ADD_FAILURE() << "read a plan with a bad " << field;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ScanPlan plan;
  plan.line_method = "hough";
  expect_refused_naming(plan, "'scan.line_method'");
  plan.line_method = "cog";
  plan.laser_exposure = "sometimes";
  expect_refused_naming(plan, "'scan.laser_exposure'");
  plan.laser_exposure = "multi";
  plan.laser_exposure_factors = {};
  expect_refused_naming(plan, "'scan.laser_exposure_factors'");
  plan.laser_exposure_factors = {1, 0};
  expect_refused_naming(plan, "'scan.laser_exposure_factors'");
}

}  // namespace
}  // namespace colorscan::app
