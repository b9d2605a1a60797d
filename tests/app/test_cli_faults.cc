// Faults through colorscan-cli (docs/reliability.md, "Faults injected"): a fault injected with
// --rig sim:faults=... fails the scan with exit 1 and a message naming the frame, what happened,
// that the laser is off and how to carry on; the project records the rig without the fault, so
// `scan --resume` completes it. A full disk, made real with a file size limit (RLIMIT_FSIZE) on
// the colorscan-cli process, fails the same way without a torn file. A bad fault spec is exit 2
// naming it, with nothing written.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include "app/project/project.h"
#include "core/io/ply.h"
#include "tests/app/cli_runner.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

using colorscan::testing::CliRun;

class CliFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = colorscan::testing::MakeTestFolder("colorscan_cli_faults");
    project_ = (base_ / "project").string();
  }
  void TearDown() override { fs::remove_all(base_); }

  // Runs colorscan-cli with `arguments`; a `file_size_limit` (bytes) > 0 is set on the child
  // as RLIMIT_FSIZE: any file it writes stops growing there, as on a full disk.
  CliRun Run(std::vector<std::string> arguments, rlim_t file_size_limit = 0) const {
    return colorscan::testing::RunCliArgs(base_, std::move(arguments), file_size_limit);
  }

  std::vector<std::string> Scan(const std::string& rig) const {
    return {"scan", "--rig", rig, "--frames", "2", "--stride", "8", "--quiet", "--out", project_};
  }
  std::vector<std::string> Resume() const { return {"scan", "--resume", project_, "--quiet"}; }

  void ExpectFramesIntact(std::size_t frames) const {
    const ProjectManifest m = ReadManifest(project_);
    ASSERT_EQ(m.frames.size(), frames);
    for (const FrameRecord& f : m.frames) EXPECT_EQ(core::ReadPly(project_ + "/" + f.file).size(), f.points) << f.file;
    for (const auto& e : fs::recursive_directory_iterator(project_))
      EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos) << e.path();
  }

  fs::path base_;
  std::string project_;
};

void ExpectHas(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "no \"" << part << "\" in: " << text;
}

TEST_F(CliFaults, AnInjectedFaultFailsTheScanCleanlyAndResumeCompletesIt) {
  const CliRun failed = Run(Scan("sim:faults=missed_steps@1/100x4"));
  EXPECT_EQ(failed.exit_code, 1) << failed.err;
  ExpectHas(failed.err, "frame 1 failed: stepper: missed 4 step(s)");
  ExpectHas(failed.err, "The laser is off; the 1 completed frame(s) are kept in " + project_);
  ExpectHas(failed.err, "carry on with: colorscan-cli scan --resume " + project_);
  ASSERT_NO_FATAL_FAILURE(ExpectFramesIntact(1));
  EXPECT_EQ(ReadManifest(project_).rig, "sim");  // the rig, not its one-off fault

  const CliRun resumed = Run(Resume());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  ExpectFramesIntact(2);
}

TEST_F(CliFaults, AFullDiskFailsTheFrameWithoutATornFileAndResumeCompletesIt) {
  // Frame 0 is saved, then the scan stops at an injected fault in frame 1.
  ASSERT_EQ(Run(Scan("sim:faults=filter_stuck@1")).exit_code, 1);
  ASSERT_NO_FATAL_FAILURE(ExpectFramesIntact(1));
  // The resume meets a disk that takes a quarter of a frame's points per file, but the
  // manifest and recovery's small files still.
  const auto frame_bytes = fs::file_size(project_ + "/" + FrameFileName(0));
  const auto limit = frame_bytes / 4;
  ASSERT_GT(limit, 4 * fs::file_size(project_ + "/project.json"));
  const CliRun full = Run(Resume(), limit);
  EXPECT_EQ(full.exit_code, 1) << full.err;
  ExpectHas(full.err, "frame 1 failed: cannot write " + project_ + "/frames/frame_001.ply: File too large");
  ExpectHas(full.err, "carry on with: colorscan-cli scan --resume " + project_);
  ASSERT_NO_FATAL_FAILURE(ExpectFramesIntact(1));
  EXPECT_FALSE(fs::exists(project_ + "/" + FrameFileName(1)));

  const CliRun resumed = Run(Resume());  // room again
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  ExpectFramesIntact(2);
}

TEST_F(CliFaults, ABadFaultSpecIsRefusedNamingItAndNothingIsWritten) {
  const CliRun r = Run(Scan("sim:faults=laser_melts@1"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ExpectHas(r.err, "fault 'laser_melts@1': unknown kind 'laser_melts'");
  EXPECT_FALSE(fs::exists(project_));
  const CliRun r2 = Run(Scan("sim:faults=frame_timeout@one"));
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
  ExpectHas(r2.err, "expected KIND@FRAME[/STEP][xCOUNT]");
  EXPECT_FALSE(fs::exists(project_));
}

}  // namespace
}  // namespace colorscan::app
