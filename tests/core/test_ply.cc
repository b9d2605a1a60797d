#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"

namespace colorscan::core {
namespace {

namespace fs = std::filesystem;

class PlyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("colorscan_ply_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void WriteText(const std::string& name, const std::string& text) const { std::ofstream(Path(name), std::ios::binary) << text; }

  fs::path dir_;
};

PointCloud SampleFrame() {
  PointCloud c;
  for (int i = 0; i < 5; ++i) {
    c.positions_mm.emplace_back(1.5f * i, -2.25f * i, 100.f + i);
    c.colors.push_back({std::uint8_t(10 * i), std::uint8_t(200 - i), 255});
    c.normals.emplace_back(0.f, 0.f, 1.f);
    c.curvature.push_back(0.01f * i);
    c.quality.push_back(0.2f * i);
    c.step.push_back(100 + i);
    c.row.push_back(7 * i);
  }
  c.faces = {{0, 1, 2}, {2, 3, 4}};
  return c;
}

void ExpectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.positions_mm[i], b.positions_mm[i]);
    EXPECT_EQ(a.colors[i], b.colors[i]);
    EXPECT_EQ(a.normals[i], b.normals[i]);
    EXPECT_FLOAT_EQ(a.curvature[i], b.curvature[i]);
    EXPECT_FLOAT_EQ(a.quality[i], b.quality[i]);
    EXPECT_EQ(a.step[i], b.step[i]);
    EXPECT_EQ(a.row[i], b.row[i]);
  }
  EXPECT_EQ(a.faces, b.faces);
}

TEST_F(PlyTest, BinaryRoundTripKeepsEveryAttribute) {
  const PointCloud frame = SampleFrame();
  WritePly(Path("frame.ply"), frame);
  ExpectSameCloud(frame, ReadPly(Path("frame.ply")));
}

TEST_F(PlyTest, AsciiRoundTripKeepsEveryAttribute) {
  const PointCloud frame = SampleFrame();
  WritePly(Path("frame.ply"), frame, PlyEncoding::kAscii);
  EXPECT_EQ(ReadWholeFile(Path("frame.ply")).rfind("ply\nformat ascii 1.0\n", 0), 0u);
  ExpectSameCloud(frame, ReadPly(Path("frame.ply")));
}

TEST_F(PlyTest, ReadsOtherPropertyOrdersTypesAndUnknownElements) {
  WriteText("other.ply",
            "ply\nformat ascii 1.0\ncomment from another program\nelement camera 1\nproperty float focal\n"
            "element vertex 2\nproperty float confidence\nproperty double z\nproperty double y\nproperty double x\n"
            "property float red\nproperty float green\nproperty float blue\n"
            "element face 1\nproperty list uint int vertex_index\nend_header\n"
            "16.0\n0.5 3 2 1 1.0 0.5 0.0\n0.7 6 5 4 0 0 1\n4 0 1 0 1\n");
  const PointCloud cloud = ReadPly(Path("other.ply"));
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.positions_mm[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(cloud.positions_mm[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(cloud.colors[0], (Rgb8{255, 128, 0}));  // float colors are 0..1
  // The quad becomes two triangles.
  ASSERT_EQ(cloud.faces.size(), 2u);
  EXPECT_EQ(cloud.faces[1], (std::array<std::int32_t, 3>{0, 0, 1}));
  EXPECT_FALSE(cloud.has_normals());
}

TEST_F(PlyTest, ReadsBigEndianBinary) {
  std::string body = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                     "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (float value : {1.0f, -2.0f, 3.5f}) {
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    for (int shift = 24; shift >= 0; shift -= 8) body += char((bits >> shift) & 0xFF);
  }
  body += std::string("\x0A\x14\x1E", 3);
  WriteText("big.ply", body);
  const PointCloud cloud = ReadPly(Path("big.ply"));
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.positions_mm[0], Eigen::Vector3f(1.0f, -2.0f, 3.5f));
  EXPECT_EQ(cloud.colors[0], (Rgb8{10, 20, 30}));
}

TEST_F(PlyTest, BadFilesAreRefusedWithAMessageNamingTheFile) {
  WriteText("not.ply", "hello\n");
  WriteText("truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n1234");
  WriteText("no_xyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float q\nend_header\n1\n");
  WriteText("bad_face.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n3 0 0 5\n");
  for (const std::string name : {"not.ply", "truncated.ply", "no_xyz.ply", "bad_face.ply", "missing.ply"}) {
    try {
      ReadPly(Path(name));
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST_F(PlyTest, AFailedWriteLeavesTheOldFileIntact) {
  WritePly(Path("frame.ply"), SampleFrame());
  const std::string before = ReadWholeFile(Path("frame.ply"));
  PointCloud broken = SampleFrame();
  broken.colors.pop_back();  // attribute sizes disagree: refused before anything is written
  EXPECT_THROW(WritePly(Path("frame.ply"), broken), RuntimeError);
  EXPECT_EQ(ReadWholeFile(Path("frame.ply")), before);
  for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_EQ(entry.path().filename(), "frame.ply");
}

}  // namespace
}  // namespace colorscan::core
