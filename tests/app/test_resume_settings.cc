// `scan --resume` carries on with the settings the scan was started with (docs/project-format.md,
// version 3): the line method and the laser exposure control are kept in the project's plan,
// so a resumed frame is made exactly like the frames before it. On a noise-free simulated rig
// (the same pictures every time) a frame scanned again by a resume must equal, byte for byte,
// the one the first run made; scanned with the defaults it would not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/project/project.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "tests/app/cli_runner.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

class ResumeSettings : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = colorscan::testing::MakeTestFolder("colorscan_resume_settings");
    core::WriteFileAtomically(Path("quiet-rig.json"),
                              R"({"format": "colorscan-rig", "version": 1, "camera": {"noise": false}})");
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
  const std::string first_run = core::ReadWholeFile(project + "/frames/frame_001.ply");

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
  EXPECT_TRUE(core::ReadWholeFile(project + "/frames/frame_001.ply") == first_run)
      << "the resumed frame differs from the one the first run made with the same settings";
  EXPECT_FALSE(core::ReadWholeFile(defaults + "/frames/frame_001.ply") == first_run)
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
