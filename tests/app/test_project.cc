#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/project/project.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Project, ManifestRoundTrip) {
  const fs::path dir = FreshDir("colorscan_manifest");
  ProjectManifest m;
  m.rig = "sim";
  m.calibration_source = "simulator truth";
  FrameRecord f;
  f.index = 0;
  f.file = FrameFileName(0);
  f.points = 123456;
  f.step_count = 390;
  m.frames = {f};
  WriteManifest(dir.string(), m);
  const ProjectManifest back = ReadManifest(dir.string());
  EXPECT_EQ(back.rig, "sim");
  ASSERT_EQ(back.frames.size(), 1u);
  EXPECT_EQ(back.frames[0].file, "frames/frame_000.ply");
  EXPECT_EQ(back.frames[0].points, 123456u);
  fs::remove_all(dir);
}

// scan --paint-correction is recorded in the plan only when on (an optional field): a resumed
// frame is then made like the others, and a manifest without it reads as off.
TEST(Project, ThePaintCorrectionIsRecordedOnlyWhenOnAndReadBack) {
  const fs::path dir = FreshDir("colorscan_manifest_paint");
  ProjectManifest m;
  m.rig = "sim";
  WriteManifest(dir.string(), m);
  EXPECT_EQ(core::ReadWholeFile((dir / "project.json").string()).find("paint_correction"), std::string::npos);
  EXPECT_FALSE(ReadManifest(dir.string()).plan.paint_correction);
  m.plan.paint_correction = true;
  WriteManifest(dir.string(), m);
  EXPECT_TRUE(ReadManifest(dir.string()).plan.paint_correction);
  std::string text = core::ReadWholeFile((dir / "project.json").string());
  text.replace(text.find("\"paint_correction\": true"), std::string("\"paint_correction\": true").size(),
               "\"paint_correction\": \"yes\"");
  std::ofstream(dir / "project.json") << text;
  try {
    ReadManifest(dir.string());
    ADD_FAILURE() << "a string was read as the paint correction";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scan.paint_correction"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Project, ANewerManifestVersionIsRefusedNotMisread) {
  const fs::path dir = FreshDir("colorscan_manifest_new");
  std::ofstream(dir / "project.json") << R"({"format": "colorscan-project", "version": 7, "rig": "sim",
                                            "calibration": "calibration.json", "frames": []})";
  try {
    ReadManifest(dir.string());
    ADD_FAILURE() << "a version 7 manifest was read";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Project, OutputFolderIsRefusedWhenNotEmptyUnlessForced) {
  const fs::path dir = FreshDir("colorscan_out");
  std::ofstream(dir / "keep.txt") << "precious";
  EXPECT_THROW(PrepareOutputDirectory(dir.string(), false), core::InputError);
  EXPECT_EQ(core::ReadWholeFile((dir / "keep.txt").string()), "precious");
  EXPECT_NO_THROW(PrepareOutputDirectory(dir.string(), true));
  EXPECT_NO_THROW(PrepareOutputDirectory((dir / "new" / "deeper").string(), false));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace colorscan::app
