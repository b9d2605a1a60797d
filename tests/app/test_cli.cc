// colorscan-cli as a user meets it: exit codes (docs CLI.md), messages that name the problem,
// and nothing overwritten on bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using colorscan::testing::CliRun;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = colorscan::testing::MakeTestFolder("colorscan_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun RunCli(const std::string& arguments) const { return colorscan::testing::RunCli(dir_, arguments); }
  static std::string Read(const std::string& path) { return colorscan::testing::ReadText(path); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(Cli, HelpListsTheCommands) {
  const CliRun r = RunCli("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* command : {"scan", "info", "demo"}) EXPECT_NE(r.out.find(command), std::string::npos) << command;
  EXPECT_EQ(RunCli("scan --help").exit_code, 0);
}

TEST_F(Cli, BadUsageExitsWithTwoAndSaysWhy) {
  CliRun r = RunCli("scan --out " + Path("p") + " --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  r = RunCli("scan --out " + Path("p") + " --frames 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
  r = RunCli("scan --rig warp-drive --out " + Path("p"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("warp-drive"), std::string::npos) << r.err;
  EXPECT_EQ(RunCli("").exit_code, 2);
  EXPECT_FALSE(fs::exists(Path("p")));  // nothing was created on bad input
}

TEST_F(Cli, ANonEmptyOutputFolderIsNotOverwritten) {
  fs::create_directories(Path("project"));
  std::ofstream(Path("project/project.json")) << "my earlier scan";
  const CliRun r = RunCli("scan --frames 1 --out " + Path("project"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(colorscan::core::ReadWholeFile(Path("project/project.json")), "my earlier scan");
}

TEST_F(Cli, BadInputFilesAreNamed) {
  std::ofstream(Path("cal.json")) << "{\"format\": \"colorscan-calibration\", \"version\": 1}";
  CliRun r = RunCli("scan --calibration " + Path("cal.json") + " --out " + Path("p"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cal.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("camera"), std::string::npos) << r.err;
  r = RunCli("scan --object " + Path("missing.obj") + " --out " + Path("p"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
  r = RunCli("info " + Path("nothing.ply"));
  EXPECT_EQ(r.exit_code, 2);
  std::ofstream(Path("broken.ply")) << "ply\nformat ascii 1.0\nelement vertex 3\n";
  r = RunCli("info " + Path("broken.ply"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.ply"), std::string::npos) << r.err;
}

TEST_F(Cli, ScanWritesAFrameThatInfoDescribes) {
  const CliRun scan = RunCli("scan --rig sim --frames 1 --stride 8 --quiet --out " + Path("p"));
  ASSERT_EQ(scan.exit_code, 0) << scan.err;
  const colorscan::core::PointCloud frame = colorscan::core::ReadPly(Path("p/frames/frame_000.ply"));
  EXPECT_GT(frame.size(), 5000u);
  EXPECT_TRUE(frame.has_colors());
  const CliRun info = RunCli("info " + Path("p/frames/frame_000.ply"));
  EXPECT_EQ(info.exit_code, 0);
  EXPECT_NE(info.out.find("points: " + std::to_string(frame.size())), std::string::npos) << info.out;
  EXPECT_EQ(RunCli("info " + Path("p")).exit_code, 0);
  EXPECT_EQ(RunCli("info " + Path("p/calibration.json")).exit_code, 0);
}

// Issue 4: a scanned frame's PLY carries the frame geometry: normals facing the camera,
// curvature, faces, its organized index (CLI.md, "Files").
TEST_F(Cli, ScannedFramesCarryNormalsCurvatureAndFaces) {
  const CliRun scan = RunCli("scan --rig sim --frames 1 --stride 8 --quiet --out " + Path("p"));
  ASSERT_EQ(scan.exit_code, 0) << scan.err;
  const colorscan::core::PointCloud frame = colorscan::core::ReadPly(Path("p/frames/frame_000.ply"));
  ASSERT_TRUE(frame.has_normals());
  ASSERT_TRUE(frame.has_curvature());
  ASSERT_TRUE(frame.has_organized_index());
  EXPECT_GT(frame.faces.size(), frame.size());  // about two triangles per point of the grid
  for (const auto& n : frame.normals) EXPECT_NEAR(n.norm(), 1.f, 1e-4f);
  for (float c : frame.curvature) EXPECT_TRUE(c >= 0 && c <= 1.f / 3 + 1e-5f);
}

// Issue 4: the line method and the laser exposure control are chosen on the command line; bad
// values exit 2 naming the option before anything is created.
TEST_F(Cli, LineMethodAndLaserExposureAreChosenOnTheCommandLine) {
  CliRun r = RunCli("scan --rig sim:ideal --line-method hessian --out " + Path("p"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--line-method"), std::string::npos) << r.err;
  r = RunCli("scan --rig sim:ideal --laser-exposure multi --laser-exposure-factors 0 --out " + Path("p"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--laser-exposure-factors"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Path("p")));
  const CliRun plain = RunCli("scan --rig sim:ideal --stride 16 --quiet --out " + Path("gaussian"));
  const CliRun steger = RunCli("scan --rig sim:ideal --stride 16 --quiet --line-method steger --laser-exposure multi "
                               "--laser-exposure-factors 1,4 --out " + Path("steger"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(steger.exit_code, 0) << steger.err;
  const std::size_t plain_points = colorscan::core::ReadPly(Path("gaussian/frames/frame_000.ply")).size();
  const std::size_t steger_points = colorscan::core::ReadPly(Path("steger/frames/frame_000.ply")).size();
  EXPECT_GT(steger_points, 3000u);
  EXPECT_NE(steger_points, plain_points);  // the options took effect
}

TEST_F(Cli, InterruptStopsCleanlyWith130AndKeepsTheProjectReadable) {
  // SIGINT once the first frame is on disk, mid-way through a 20-frame scan.
  const pid_t pid = colorscan::testing::StartCli("scan --rig sim --frames 20 --stride 4 --quiet --out " + Path("p"),
                                                 Path("out.txt"), Path("err.txt"));
  ASSERT_GE(pid, 0);
  // Wait (at most 5 minutes, for a loaded machine) for the first frame, then interrupt.
  for (int i = 0; i < 3000 && !fs::exists(Path("p/frames/frame_000.ply")); ++i) ::usleep(100000);
  ASSERT_TRUE(fs::exists(Path("p/frames/frame_000.ply")));
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = Read(Path("err.txt"));
  EXPECT_NE(err.find("laser off"), std::string::npos) << err;
  const CliRun info = RunCli("info " + Path("p"));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("frames: "), std::string::npos);
  EXPECT_EQ(info.out.find("frames: 20"), std::string::npos) << "the scan was not interrupted: " << info.out;
  // Every frame the manifest names is complete on disk; no partial file is left behind.
  for (const auto& entry : fs::directory_iterator(Path("p/frames")))
    EXPECT_EQ(entry.path().extension(), ".ply") << entry.path();
}

}  // namespace
