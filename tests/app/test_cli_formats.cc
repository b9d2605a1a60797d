// export, info and reprocess as a user meets them: formats by name and extension, exit code 2
// with the problem named on bad input, and nothing overwritten.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/atomic_file.h"
#include "core/io/model_file.h"
#include "core/io/ply.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using colorscan::core::PointCloud;

using colorscan::testing::CliRun;

class CliFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = colorscan::testing::MakeTestFolder("colorscan_clifmt");
    PointCloud mesh;
    mesh.positions_mm = {{100, 200, 10}, {110, 200, 10}, {100, 220, 10}, {100, 200, 40}};
    mesh.colors = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}};
    mesh.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    colorscan::core::WritePly(Path("mesh.ply"), mesh);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliRun Run(const std::string& arguments) const { return colorscan::testing::RunCli(dir_, arguments); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CliFormats, ExportWritesEveryFormatThatInfoReadsBack) {
  for (const char* name : {"m.ply", "m.obj", "m.stl", "m.xyz", "m.csv"}) {
    const CliRun r = Run("export " + Path("mesh.ply") + " --out " + Path(name));
    ASSERT_EQ(r.exit_code, 0) << name << r.err;
    const CliRun info = Run("info " + Path(name));
    EXPECT_EQ(info.exit_code, 0) << name << info.err;
    EXPECT_NE(info.out.find("points: 4"), std::string::npos) << name << info.out;
  }
  EXPECT_NE(Run("info " + Path("m.stl")).out.find("faces: 4"), std::string::npos);
  EXPECT_EQ(Run("export " + Path("mesh.ply") + " --out " + Path("a.ply") + " --format ply-ascii").exit_code, 0);
  EXPECT_EQ(colorscan::core::ReadWholeFile(Path("a.ply")).rfind("ply\nformat ascii", 0), 0u);
}

TEST_F(CliFormats, ExportRecentresAndTurnsTheUpAxis) {
  ASSERT_EQ(Run("export " + Path("mesh.ply") + " --out " + Path("y.ply") + " --up y").exit_code, 0);
  const PointCloud y = colorscan::core::ReadPly(Path("y.ply"));
  // World box x 100..110, y 200..220, z 10..40; +y up: the height (30 mm) is along y, from 0.
  EXPECT_TRUE(y.positions_mm[3].isApprox(Eigen::Vector3f(-5, 30, 10)));
  EXPECT_TRUE(y.positions_mm[0].isApprox(Eigen::Vector3f(-5, 0, 10)));
  ASSERT_EQ(Run("export " + Path("mesh.ply") + " --out " + Path("raw.ply") + " --no-recenter").exit_code, 0);
  EXPECT_EQ(colorscan::core::ReadPly(Path("raw.ply")).positions_mm[0], Eigen::Vector3f(100, 200, 10));
}

TEST_F(CliFormats, BadExportsExitWithTwoNameTheProblemAndOverwriteNothing) {
  CliRun r = Run("export " + Path("mesh.ply") + " --out " + Path("m.gltf"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
  r = Run("export " + Path("mesh.ply") + " --out " + Path("m.ply") + " --format jpeg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("jpeg"), std::string::npos) << r.err;
  r = Run("export " + Path("mesh.ply") + " --out " + Path("m.ply") + " --up x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--up"), std::string::npos) << r.err;
  std::ofstream(Path("keep.ply")) << "precious";
  r = Run("export " + Path("mesh.ply") + " --out " + Path("keep.ply"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(colorscan::core::ReadWholeFile(Path("keep.ply")), "precious");
  std::ofstream(Path("points.xyz")) << "1 2 3\n4 5 6\n";
  r = Run("export " + Path("points.xyz") + " --out " + Path("points.stl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("STL"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Path("points.stl")));
  std::ofstream(Path("broken.stl")) << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nope\n";
  r = Run("info " + Path("broken.stl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.stl"), std::string::npos) << r.err;
}

TEST_F(CliFormats, ReprocessRefusesBadInputWithTwo) {
  CliRun r = Run("reprocess " + Path("nothing") + " --calibration " + Path("none.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;
  r = Run("scan --resume " + Path("nothing"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a project"), std::string::npos) << r.err;
  r = Run("scan --resume " + Path("a") + " --out " + Path("b"));
  EXPECT_EQ(r.exit_code, 2);
  r = Run("scan --resume " + Path("a") + " --frames 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
}

}  // namespace
