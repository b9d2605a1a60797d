// Damaged and hostile model files: every reader says what is wrong and where, and never
// crashes, hangs or allocates what the file cannot hold. The inputs the fuzzers found are
// kept in tests/core/fuzz_regressions/ and replayed here.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/model_file.h"
#include "core/io/pcd.h"
#include "core/io/ply.h"
#include "core/io/stl.h"
#include "core/io/xyz.h"
#include "tests/core/format_test_util.h"

namespace colorscan::core {
namespace {

using testing::ScratchDir;

class BadFiles : public ScratchDir {
 protected:
  // The reader must refuse the file with an InputError whose message contains `says`.
  template <typename Read>
  void ExpectRefused(const std::string& name, const std::string& bytes, Read read, const std::string& says) {
    WriteBytes(name, bytes);
    const auto start = std::chrono::steady_clock::now();
    try {
      read(Path(name));
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << "the message names the file: " << e.what();
    }
    // A refusal is immediate: nothing was read or allocated for the declared counts.
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2)) << name;
  }
};

const std::string kPlyHead = "ply\nformat binary_little_endian 1.0\n";

TEST_F(BadFiles, PlyTruncatedBodyNamesTheElementAndByte) {
  std::string bytes = kPlyHead + "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  bytes += std::string(3 * 12 - 5, '\0');
  ExpectRefused("t.ply", bytes, ReadPly, "element 'vertex'");
}

TEST_F(BadFiles, PlyHugeCountsAreRefusedBeforeAllocating) {
  ExpectRefused("huge.ply", kPlyHead + "element vertex 4000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n" +
                                std::string(64, '\0'),
                ReadPly, "declares 4000000000000 records");
  // A face list claiming 4 billion indices in a small file.
  std::string faces = kPlyHead + "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                                 "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  faces += std::string(12, '\0') + std::string("\xff\xff\xff\xff", 4) + std::string(8, '\0');
  ExpectRefused("list.ply", faces, ReadPly, "more than the rest of the file holds");
  // An element without properties and a count of 10^18 is skipped, not looped over.
  WriteBytes("empty.ply", kPlyHead + "element junk 1000000000000000000\nelement vertex 1\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n" + std::string(12, '\0'));
  EXPECT_EQ(ReadPly(Path("empty.ply")).size(), 1u);
}

TEST_F(BadFiles, PlyWrongTypesAndCountsAreNamed) {
  ExpectRefused("type.ply", kPlyHead + "element vertex 1\nproperty quaternion x\nend_header\n", ReadPly, "quaternion");
  ExpectRefused("count.ply", kPlyHead + "element vertex -3\nproperty float x\nend_header\n", ReadPly, "bad element line");
  ExpectRefused("list.ply", kPlyHead + "element face 1\nproperty list float int vertex_indices\nend_header\n", ReadPly,
                "bad list property");
  ExpectRefused("noxyz.ply", kPlyHead + "element vertex 1\nproperty float u\nend_header\n\0\0\0\0", ReadPly, "no x, y, z");
  ExpectRefused("face.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n3 0 1 7\n",
                ReadPly, "face 0 names vertex 1");
  ExpectRefused("nanlist.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\nnan 0 0 0\n",
                ReadPly, "bad list length");
  ExpectRefused("garbage.ply", std::string("\x7f" "ELF\x02\x01\x01", 7) + std::string(5000, 'x'), ReadPly, "not a valid PLY");
  ExpectRefused("noend.ply", "ply\nformat ascii 1.0\n" + std::string(2 << 20, ' '), ReadPly, "no 'end_header'");
}

TEST_F(BadFiles, StlWrongCountAndBadAsciiAreNamed) {
  std::string bin(84, ' ');
  const std::uint32_t count = 1000000;
  std::memcpy(bin.data() + 80, &count, 4);
  ExpectRefused("count.stl", bin + std::string(100, '\0'), ReadStl, "declares 1000000 triangles");
  ExpectRefused("ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n", ReadStl, "bad vertex coordinate");
  ExpectRefused("short.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n", ReadStl,
                "2 corners");
  ExpectRefused("tiny.stl", "abc", ReadStl, "shorter than a binary header");
}

TEST_F(BadFiles, PcdHostileHeadersAreNamed) {
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  ExpectRefused("big.pcd", head + "WIDTH 4000000000\nHEIGHT 1\nPOINTS 4000000000\nDATA binary\n" + std::string(24, '\0'),
                ReadPcd, "truncated");
  ExpectRefused("mismatch.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n", ReadPcd,
                "same number of entries");
  ExpectRefused("size.pcd", "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n", ReadPcd, "SIZE 3");
  const std::uint32_t sizes[2] = {4, 4000000000u};
  ExpectRefused("lzf.pcd", head + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_compressed\n" +
                               std::string(reinterpret_cast<const char*>(sizes), 8) + "abcd",
                ReadPcd, "compressed sizes");
  ExpectRefused("nodata.pcd", head + "POINTS 1\n", ReadPcd, "no DATA line");
  // 2^62 points of 12 bytes: the byte count would wrap around to 0 and match empty data.
  const std::uint32_t zero[2] = {0, 0};
  ExpectRefused("wrap.pcd", head + "POINTS 4611686018427387904\nDATA binary_compressed\n" +
                                std::string(reinterpret_cast<const char*>(zero), 8),
                ReadPcd, "too large");
}

TEST_F(BadFiles, EveryReaderRefusesBinaryGarbage) {
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = char((i * 2654435761u) >> 13);
  for (const char* name : {"g.ply", "g.stl", "g.xyz", "g.csv", "g.pcd", "g.obj"}) {
    WriteBytes(name, garbage);
    EXPECT_THROW(ReadModel(Path(name)), InputError) << name;
  }
}

TEST_F(BadFiles, MissingFilesAreNamed) {
  for (const char* name : {"none.ply", "none.stl", "none.xyz", "none.pcd", "none.obj"}) {
    try {
      ReadModel(Path(name));
      ADD_FAILURE() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

// Every input a fuzzer ever found a fault with, replayed against its reader: it must now be
// refused with an InputError or read, never crash (this suite also runs under ASan).
TEST(FuzzRegressions, EveryKeptInputIsReadOrRefusedCleanly) {
  const std::filesystem::path root = std::filesystem::path(COLORSCAN_TEST_DATA_DIR) / "fuzz_regressions";
  ASSERT_TRUE(std::filesystem::exists(root)) << root;
  std::size_t replayed = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    const std::string reader = entry.path().parent_path().filename().string();
    const std::string bytes = ReadWholeFile(entry.path().string());
    const std::string name = entry.path().string();
    try {
      if (reader == "ply") ReadPlyBytes(bytes, name);
      else if (reader == "stl") ReadStlBytes(bytes, name);
      else if (reader == "xyz") ReadXyzBytes(bytes, name);
      else if (reader == "pcd") ReadPcdBytes(bytes, name);
      else ADD_FAILURE() << "no reader for folder " << reader;
    } catch (const InputError&) {
    }
    ++replayed;
  }
  EXPECT_GT(replayed, 0u);
}

}  // namespace
}  // namespace colorscan::core
