// Every fault the simulated rig can inject (hardware/sim/sim_faults.h), in a two-frame scan
// whose second frame meets it (docs/reliability.md, "Faults injected"). A fault the scan can
// ride out (a timeout retried, a camera that comes back) leaves both frames on the true
// surface; any other fails the frame with a message saying what happened, the laser off (the
// device and the laser's own record agree), the first frame intact on disk, and a resume on
// the rig completes the project with the second frame on its true surface.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/project/recovery.h"
#include "app/scan/scan_session.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 2;
constexpr int kStride = 8;             // 49 laser pictures a frame: the paths, not the detail, are under test
constexpr double kSurfaceRmsMm = 0.05; // as test_kill_resume: a frame scanned where the plan put the object (sim:ideal)

struct FaultCase {
  const char* name;
  const char* faults;  // sim:faults=...
  bool frame_fails;
  const char* message;  // part of the failure's message (what happened)
};

// Test names show the fault spec, not the struct's bytes.
void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.faults; }

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  return last;
}

ScanOptions Options(const std::string& dir, int first_frame) {
  ScanOptions options;
  options.frames = kFrames;
  options.project_dir = dir;
  options.frame.step_stride = kStride;
  options.first_frame = first_frame;
  options.plan = {kFrames, kStride, 1, "", false};
  return options;
}

// The manifest's frames are whole on disk (read back), and nothing half-written is left.
void ExpectFramesIntact(const std::string& dir, std::size_t frames) {
  const ProjectManifest m = ReadManifest(dir);
  ASSERT_EQ(m.frames.size(), frames);
  const GroundTruth truth = ReadGroundTruth(dir + "/ground_truth");
  for (const FrameRecord& f : m.frames) {
    const core::PointCloud cloud = core::ReadPly(dir + "/" + f.file);
    EXPECT_EQ(cloud.size(), f.points) << f.file;
    EXPECT_GT(cloud.size(), 5000u) << f.file;
    EXPECT_LE(MeasureFrame(cloud, truth, f.index).surface_rms_mm, kSurfaceRmsMm) << f.file;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos) << e.path();
}

class ScanFaults : public ::testing::TestWithParam<FaultCase> {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("colorscan_faults_" + std::to_string(getpid()) + "_" + GetParam().name);
    fs::remove_all(base_);
    fs::create_directories(base_);
    dir_ = (base_ / "project").string();
    log_ = (base_ / "laser.log").string();
  }
  void TearDown() override { fs::remove_all(base_); }

  fs::path base_;
  std::string dir_, log_;
};

TEST_P(ScanFaults, FailsCleanlyOrRidesItOutAndTheProjectCompletes) {
  const FaultCase& c = GetParam();
  hw::Rig rig = hw::OpenRig(std::string("sim:ideal:faults=") + c.faults + ":laser_log=" + log_);
  PrepareOutputDirectory(dir_, false);
  core::SilentProgress progress;
  if (!c.frame_fails) {
    const ScanResult result = ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal", "test", Options(dir_, 0), progress);
    EXPECT_FALSE(result.cancelled);
    EXPECT_EQ(LastLine(log_), "off");
    ExpectFramesIntact(dir_, kFrames);
    return;
  }
  try {
    ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal", "test", Options(dir_, 0), progress);
    FAIL() << "the scan went through the fault";
  } catch (const FrameFailedError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("frame 1 failed: "), std::string::npos) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
    EXPECT_NE(what.find("The laser is off; the 1 completed frame(s) are kept in " + dir_), std::string::npos) << what;
  }
  EXPECT_FALSE(rig.laser->IsOn());
  EXPECT_EQ(LastLine(log_), "off");  // the laser's own record
  ASSERT_NO_FATAL_FAILURE(ExpectFramesIntact(dir_, 1));

  // The operator resumes: the project is recovered and carried on on the rig it names.
  const RecoveryReport recovered = RecoverProject(dir_);
  ASSERT_EQ(recovered.manifest.frames.size(), 1u);
  hw::Rig again = hw::OpenRig(recovered.manifest.rig);
  ScanProject(again, again.simulation->true_calibration(), "sim:ideal", "test", Options(dir_, 1), progress);
  ExpectFramesIntact(dir_, kFrames);
}

// Frame 1, from laser step 100 on (the sweep's 13th picture at stride 8).
INSTANTIATE_TEST_SUITE_P(
    SimulatedRig, ScanFaults,
    ::testing::Values(FaultCase{"TimeoutsRetried", "frame_timeout@1/100x2", false, ""},
                      FaultCase{"TimeoutsPersist", "frame_timeout@1/100x3", true, "no picture within the timeout"},
                      FaultCase{"IncompletePictures", "incomplete@1/100x3", true, "the picture arrived incomplete"},
                      FaultCase{"CameraVanishesAndComesBack", "camera_lost@1/100", false, ""},
                      FaultCase{"CameraVanishesForGood", "camera_lost@1/100x2", true, "not found when reopening it"},
                      FaultCase{"StepperMissesSteps", "missed_steps@1/100x4", true, "stepper: missed 4 step(s)"},
                      FaultCase{"FilterStuck", "filter_stuck@1", true, "filter: did not reach the closed position"},
                      FaultCase{"GpioError", "gpio_error@1/100", true, "laser.enable: setting the GPIO line failed"},
                      FaultCase{"PipelineError", "pipeline_error@1/100", true, "laser picture of 640x512"}),
    [](const ::testing::TestParamInfo<FaultCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace colorscan::app
