// Round trips of every model format colorscan writes, and reading files as other programs
// write them (docs/formats.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/model_file.h"
#include "core/io/pcd.h"
#include "core/io/stl.h"
#include "core/io/xyz.h"
#include "tests/core/format_test_util.h"

namespace colorscan::core {
namespace {

using testing::ScratchDir;
using testing::Spiral;
using testing::Tetrahedron;

class Formats : public ScratchDir {};

void ExpectSamePositions(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.positions_mm[i], b.positions_mm[i]) << "point " << i;
}

TEST_F(Formats, PlyBinaryAndAsciiRoundTripAMeshWithColorsAndNormals) {
  for (ModelFormat f : {ModelFormat::kPly, ModelFormat::kPlyAscii}) {
    WriteModel(Path("m.ply"), Tetrahedron(), f);
    const PointCloud back = ReadModel(Path("m.ply"));
    ExpectSamePositions(Tetrahedron(), back);
    EXPECT_EQ(back.colors, Tetrahedron().colors);
    EXPECT_EQ(back.normals, Tetrahedron().normals);
    EXPECT_EQ(back.faces, Tetrahedron().faces);
  }
}

TEST_F(Formats, ObjRoundTripKeepsVertexOrderColorsAndFacesAndWritesItsMtl) {
  WriteModel(Path("m.obj"), Tetrahedron(), ModelFormat::kObj);
  EXPECT_TRUE(std::filesystem::exists(Path("m.mtl")));
  EXPECT_NE(ReadWholeFile(Path("m.obj")).find("mtllib m.mtl"), std::string::npos);
  EXPECT_NE(ReadWholeFile(Path("m.obj")).find("units: mm"), std::string::npos);
  const PointCloud back = ReadModel(Path("m.obj"));
  ExpectSamePositions(Tetrahedron(), back);
  EXPECT_EQ(back.colors, Tetrahedron().colors);  // 8-bit colors survive the 0..1 text
  EXPECT_EQ(back.faces, Tetrahedron().faces);
}

TEST_F(Formats, ObjOfAPointCloudIsVerticesOnly) {
  const PointCloud spiral = Spiral(300);
  WriteModel(Path("p.obj"), spiral, ModelFormat::kObj);
  const PointCloud back = ReadModel(Path("p.obj"));
  ExpectSamePositions(spiral, back);
  EXPECT_EQ(back.colors, spiral.colors);
  EXPECT_TRUE(back.faces.empty());
}

TEST_F(Formats, StlBinaryAndAsciiRoundTripTheTriangles) {
  for (ModelFormat f : {ModelFormat::kStl, ModelFormat::kStlAscii}) {
    WriteModel(Path("m.stl"), Tetrahedron(), f);
    const PointCloud back = ReadModel(Path("m.stl"));
    // Shared corners are merged back (in first-use order): 4 vertices, each face the same
    // three corners in the same winding.
    ASSERT_EQ(back.size(), 4u);
    ASSERT_EQ(back.faces.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(back.positions_mm[back.faces[k][c]], Tetrahedron().positions_mm[Tetrahedron().faces[k][c]]);
    EXPECT_FALSE(back.has_colors());  // STL keeps no colors
  }
  WriteModel(Path("m.stl"), Tetrahedron(), ModelFormat::kStl);
  EXPECT_EQ(std::filesystem::file_size(Path("m.stl")), 84u + 50u * 4u);
  EXPECT_EQ(ReadWholeFile(Path("m.stl")).rfind("colorscan mesh; units: mm", 0), 0u);
}

TEST_F(Formats, StlWritesFacetNormalsThatPointOutward) {
  WriteModel(Path("m.stl"), Tetrahedron(), ModelFormat::kStl);
  const std::string bytes = ReadWholeFile(Path("m.stl"));
  float normal[3];
  std::memcpy(normal, bytes.data() + 84, sizeof normal);  // face {0, 2, 1} lies in z = 0
  EXPECT_FLOAT_EQ(normal[0], 0);
  EXPECT_FLOAT_EQ(normal[1], 0);
  EXPECT_FLOAT_EQ(normal[2], -1);
}

TEST_F(Formats, ABinaryStlWhoseHeaderSaysSolidIsReadAsBinary) {
  WriteModel(Path("m.stl"), Tetrahedron(), ModelFormat::kStl);
  std::string bytes = ReadWholeFile(Path("m.stl"));
  bytes.replace(0, 5, "solid");
  WriteBytes("solid.stl", bytes);
  EXPECT_EQ(ReadStl(Path("solid.stl")).faces.size(), 4u);
}

TEST_F(Formats, StlOfAPointCloudIsRefusedByName) {
  try {
    WriteModel(Path("p.stl"), Spiral(10), ModelFormat::kStl);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point cloud"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(Path("p.stl")));
}

TEST_F(Formats, XyzAndCsvRoundTripPositionsColorsAndNormals) {
  const PointCloud spiral = Spiral(500);
  for (ModelFormat f : {ModelFormat::kXyz, ModelFormat::kCsv}) {
    const std::string path = Path(f == ModelFormat::kXyz ? "p.xyz" : "p.csv");
    WriteModel(path, spiral, f);
    const PointCloud back = ReadModel(path);
    ExpectSamePositions(spiral, back);
    EXPECT_EQ(back.colors, spiral.colors);
    ASSERT_EQ(back.normals.size(), spiral.normals.size());
    for (std::size_t i = 0; i < spiral.size(); ++i) EXPECT_NEAR((back.normals[i] - spiral.normals[i]).norm(), 0, 1e-5);
  }
  EXPECT_EQ(ReadWholeFile(Path("p.csv")).rfind("x_mm,y_mm,z_mm,red,green,blue,nx,ny,nz\n", 0), 0u);
}

TEST_F(Formats, XyzReadsHeaderlessColumnsAndNamedColumnsInAnyOrder) {
  WriteBytes("a.xyz", "# from another scanner\n1 2 3 255 128 0\n4.5\t5 6 1 2 3\n");
  PointCloud a = ReadXyz(Path("a.xyz"));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.positions_mm[1], Eigen::Vector3f(4.5f, 5, 6));
  EXPECT_EQ(a.colors[0], (Rgb8{255, 128, 0}));
  WriteBytes("b.csv", "intensity;Z;Y;X\n0.5;3;2;1\n");
  const PointCloud b = ReadXyz(Path("b.csv"));
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.positions_mm[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_FALSE(b.has_colors());
}

TEST_F(Formats, XyzNamesTheBadLine) {
  WriteBytes("bad.xyz", "1 2 3\n4 five 6\n");
  try {
    ReadXyz(Path("bad.xyz"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

std::string PcdHeader(const std::string& data, std::size_t points) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb normal_x normal_y normal_z\n"
         "SIZE 4 4 4 4 4 4 4\nTYPE F F F F F F F\nCOUNT 1 1 1 1 1 1 1\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

float PackedRgb(std::uint32_t r, std::uint32_t g, std::uint32_t b) {
  const std::uint32_t packed = (r << 16) | (g << 8) | b;
  float f;
  std::memcpy(&f, &packed, 4);
  return f;
}

TEST_F(Formats, PcdAsciiIsReadWithPackedColorsAndNormals) {
  char rgb[32];
  std::snprintf(rgb, sizeof rgb, "%.9g", PackedRgb(10, 20, 30));
  WriteBytes("a.pcd", PcdHeader("ascii", 2) + "1 2 3 " + rgb + " 0 0 1\nnan nan nan 0 0 0 1\n");
  const PointCloud c = ReadPcd(Path("a.pcd"));
  ASSERT_EQ(c.size(), 1u);  // the NaN point (a hole of an organized cloud) is left out
  EXPECT_EQ(c.positions_mm[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(c.colors[0], (Rgb8{10, 20, 30}));
  EXPECT_EQ(c.normals[0], Eigen::Vector3f(0, 0, 1));
}

std::string PcdRecords(bool field_major) {
  const float points[2][7] = {{1, 2, 3, PackedRgb(200, 100, 50), 1, 0, 0}, {-4, 5.5f, 6, PackedRgb(1, 2, 3), 0, 1, 0}};
  std::string bytes;
  for (int a = 0; a < (field_major ? 7 : 2); ++a)
    for (int b = 0; b < (field_major ? 2 : 7); ++b)
      bytes.append(reinterpret_cast<const char*>(field_major ? &points[b][a] : &points[a][b]), 4);
  return bytes;
}

void ExpectTwoPcdPoints(const PointCloud& c) {
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.positions_mm[1], Eigen::Vector3f(-4, 5.5f, 6));
  EXPECT_EQ(c.colors[0], (Rgb8{200, 100, 50}));
  EXPECT_EQ(c.normals[1], Eigen::Vector3f(0, 1, 0));
}

TEST_F(Formats, PcdBinaryIsRead) {
  WriteBytes("b.pcd", PcdHeader("binary", 2) + PcdRecords(false));
  ExpectTwoPcdPoints(ReadPcd(Path("b.pcd")));
}

TEST_F(Formats, PcdBinaryCompressedIsRead) {
  // LZF data of literal runs only (control byte = run length - 1, at most 32 bytes a run).
  const std::string raw = PcdRecords(true);
  std::string lzf;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    lzf += char(n - 1);
    lzf += raw.substr(i, n);
  }
  const std::uint32_t sizes[2] = {std::uint32_t(lzf.size()), std::uint32_t(raw.size())};
  WriteBytes("c.pcd", PcdHeader("binary_compressed", 2) + std::string(reinterpret_cast<const char*>(sizes), 8) + lzf);
  ExpectTwoPcdPoints(ReadPcd(Path("c.pcd")));
}

// Binary vertices in another program's order and types, in both byte orders: the copy fast
// path must only take the fields it can copy and convert the rest.
TEST_F(Formats, BinaryPlyOfOtherOrdersAndTypesIsReadInBothByteOrders) {
  for (const bool big : {false, true}) {
    std::string bytes = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                        " 1.0\nelement vertex 2\nproperty double z\nproperty float x\nproperty uchar junk\n"
                        "property float y\nproperty uchar blue\nproperty uchar green\nproperty uchar red\nend_header\n";
    auto put = [&](auto value) {
      char raw[sizeof value];
      std::memcpy(raw, &value, sizeof value);
      if (big) std::reverse(raw, raw + sizeof value);
      bytes.append(raw, sizeof value);
    };
    for (int i = 0; i < 2; ++i) {
      put(double(3 + 10 * i));
      put(float(1 + 10 * i));
      put(std::uint8_t(99));
      put(float(2 + 10 * i));
      put(std::uint8_t(30 + i));
      put(std::uint8_t(20 + i));
      put(std::uint8_t(10 + i));
    }
    WriteBytes("o.ply", bytes);
    const PointCloud c = ReadModel(Path("o.ply"));
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c.positions_mm[1], Eigen::Vector3f(11, 12, 13)) << (big ? "big" : "little");
    EXPECT_EQ(c.colors[1], (Rgb8{11, 21, 31})) << (big ? "big" : "little");
  }
}

TEST_F(Formats, EveryWritableFormatIsChosenByNameAndExtension) {
  for (const char* name : {"ply", "ply-ascii", "obj", "stl", "stl-ascii", "xyz", "csv", "pcd"}) {
    const auto f = ModelFormatNamed(name);
    ASSERT_TRUE(f) << name;
    EXPECT_EQ(ModelFormatName(*f), name);
  }
  EXPECT_FALSE(ModelFormatNamed("gltf"));
  EXPECT_EQ(ModelFormatForPath("a/B.STL"), ModelFormat::kStl);
  EXPECT_EQ(ModelFormatForPath("scan.pcd"), ModelFormat::kPcd);
  EXPECT_FALSE(CanWrite(ModelFormat::kPcd));
  EXPECT_THROW(ReadModel(Path("model.3ds")), InputError);
}

}  // namespace
}  // namespace colorscan::core
