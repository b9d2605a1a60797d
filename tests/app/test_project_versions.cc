// The manifest's format version: older manifests are migrated forward, never misread, and
// recovery brings a project killed at any moment back to a consistent state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/project/project.h"
#include "app/project/recovery.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

class ProjectDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() /
            (std::string("colorscan_pv_") + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/frames");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) const { std::ofstream(dir_ + "/" + name) << text; }
  void WriteFrame(int index, int points) const {
    core::PointCloud cloud;
    for (int i = 0; i < points; ++i) cloud.positions_mm.emplace_back(float(i), 0.f, 1.f);
    core::WritePly(dir_ + "/" + FrameFileName(index), cloud);
  }
  std::string dir_;
};

const char* kVersion1 = R"({"format": "colorscan-project", "version": 1, "rig": "sim", "calibration": "calibration.json",
  "calibration_source": "simulator truth", "units": "mm",
  "frames": [{"index": 0, "file": "frames/frame_000.ply", "points": 3, "first_step": 10, "step_count": 390,
              "color_exposure_us": 8000, "laser_exposure_us": 8000, "scan_seconds": 2.5}]})";

TEST_F(ProjectDir, AVersion1ManifestIsMigratedWithItsFramesAndAPlan) {
  Write("project.json", kVersion1);
  const ProjectManifest m = ReadManifest(dir_);
  EXPECT_EQ(m.read_from_version, 1);
  ASSERT_EQ(m.frames.size(), 1u);
  EXPECT_EQ(m.frames[0].first_step, 10);
  EXPECT_EQ(m.frames[0].points, 3u);
  EXPECT_EQ(m.plan.frames, 1);  // a version 1 project planned what it has
  EXPECT_EQ(m.plan.step_stride, 1);
  EXPECT_FALSE(m.plan.keep_raw);
}

TEST_F(ProjectDir, RecoveryWritesAMigratedManifestAsTheCurrentVersion) {
  Write("project.json", kVersion1);
  WriteFrame(0, 3);
  const RecoveryReport r = RecoverProject(dir_);
  EXPECT_TRUE(r.manifest_rewritten);
  EXPECT_NE(core::ReadWholeFile(dir_ + "/project.json").find("\"version\": 3"), std::string::npos);
  EXPECT_EQ(ReadManifest(dir_).read_from_version, 3);
}

// Version 2 kept no line method or laser exposure: it is read as scanned with scan's defaults.
TEST_F(ProjectDir, AVersion2ManifestIsMigratedWithTheDefaultLineMethodAndExposure) {
  Write("project.json", R"({"format": "colorscan-project", "version": 2, "rig": "sim", "calibration": "c.json",
                            "scan": {"frames": 3, "step_stride": 2, "seed": 5, "object": "", "keep_raw": false},
                            "frames": []})");
  const ProjectManifest m = ReadManifest(dir_);
  EXPECT_EQ(m.read_from_version, 2);
  EXPECT_EQ(m.plan.frames, 3);
  EXPECT_EQ(m.plan.line_method, "gaussian");
  EXPECT_EQ(m.plan.laser_exposure, "fixed");
  EXPECT_EQ(m.plan.laser_exposure_factors, (std::vector<double>{1, 4}));
}

TEST_F(ProjectDir, AManifestOfAnotherFormatOrAWrongTypeIsNamed) {
  Write("project.json", R"({"format": "something-else", "version": 1})");
  EXPECT_THROW(ReadManifest(dir_), core::InputError);
  Write("project.json", R"({"format": "colorscan-project", "version": 2, "rig": "sim", "calibration": "c.json",
                            "scan": {"frames": "many", "step_stride": 1, "seed": 1, "object": "", "keep_raw": false},
                            "frames": []})");
  try {
    ReadManifest(dir_);
    ADD_FAILURE() << "read";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scan.frames"), std::string::npos) << e.what();
  }
}

TEST_F(ProjectDir, PlanAndRawFilesRoundTrip) {
  ProjectManifest m;
  m.rig = "sim";
  m.plan = {16, 4, 7, "/objects/cat.ply", true};
  FrameRecord f;
  f.file = FrameFileName(0);
  f.raw_file = RawFileName(0);
  m.frames = {f};
  WriteManifest(dir_, m);
  const ProjectManifest back = ReadManifest(dir_);
  EXPECT_EQ(back.plan.frames, 16);
  EXPECT_EQ(back.plan.step_stride, 4);
  EXPECT_EQ(back.plan.seed, 7u);
  EXPECT_EQ(back.plan.object, "/objects/cat.ply");
  EXPECT_TRUE(back.plan.keep_raw);
  EXPECT_EQ(back.frames[0].raw_file, "raw/frame_000.raw");
}

// What a kill between "frame file renamed into place" and "manifest rewritten" leaves: a
// complete frame the manifest does not list, a torn temporary file of the next frame, and raw
// pictures of a frame whose points never arrived.
TEST_F(ProjectDir, RecoveryAdoptsTheCompleteFrameAndRemovesWhatIsTorn) {
  ProjectManifest m;
  m.rig = "sim";
  m.plan.frames = 5;
  WriteFrame(0, 3);
  FrameRecord f0;
  f0.file = FrameFileName(0);
  f0.points = 3;
  f0.step_count = 390;
  m.frames = {f0};
  WriteManifest(dir_, m);
  WriteFrame(1, 7);                                        // complete, not yet listed
  Write("frames/frame_002.ply.partial-Ab12Cd", "ply\nfor");  // torn
  fs::create_directories(dir_ + "/raw");
  Write("raw/frame_002.raw", "colorscan-raw\n...");        // its frame never completed

  const RecoveryReport r = RecoverProject(dir_);
  EXPECT_EQ(r.adopted_frames, std::vector<int>{1});
  ASSERT_EQ(r.manifest.frames.size(), 2u);
  EXPECT_EQ(r.manifest.frames[1].points, 7u);
  EXPECT_EQ(r.manifest.frames[1].step_count, 390);
  EXPECT_FALSE(fs::exists(dir_ + "/frames/frame_002.ply.partial-Ab12Cd"));
  EXPECT_FALSE(fs::exists(dir_ + "/raw/frame_002.raw"));
  EXPECT_EQ(ReadManifest(dir_).frames.size(), 2u);  // written back
  // A second recovery finds nothing to do.
  const RecoveryReport again = RecoverProject(dir_);
  EXPECT_TRUE(again.adopted_frames.empty());
  EXPECT_TRUE(again.removed_files.empty());
  EXPECT_FALSE(again.manifest_rewritten);
}

TEST_F(ProjectDir, RecoveryRefusesAFolderWithoutManifestAndAMissingListedFrame) {
  EXPECT_THROW(RecoverProject(dir_), core::InputError);
  ProjectManifest m;
  FrameRecord f;
  f.file = FrameFileName(0);
  m.frames = {f};
  WriteManifest(dir_, m);
  try {
    RecoverProject(dir_);
    ADD_FAILURE() << "recovered";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame_000.ply"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace colorscan::app
