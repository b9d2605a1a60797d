// `colorscan-cli merge` as a user meets it: bad input exits 2 with a message naming the
// problem and writes nothing (docs CLI.md).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

struct MergeRun {
  int exit_code;
  std::string err;
};

MergeRun Merge(const std::string& arguments, const fs::path& dir) {
  const std::string err = (dir / "stderr.txt").string();
  const std::string command = std::string(COLORSCAN_CLI) + " merge " + arguments + " > /dev/null 2> " + err;
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, {std::istreambuf_iterator<char>(in), {}}};
}

class MergeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("colorscan_merge_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MergeCli, AMissingProjectIsExit2NamingIt) {
  const MergeRun r = Merge((dir_ / "nowhere").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
}

TEST_F(MergeCli, AFolderWithoutProjectJsonIsExit2) {
  fs::create_directories(dir_ / "p");
  const MergeRun r = Merge((dir_ / "p").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("project.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "p" / "registration.json"));
}

TEST_F(MergeCli, InvalidJsonIsExit2AndNothingIsWritten) {
  fs::create_directories(dir_ / "p");
  std::ofstream(dir_ / "p" / "project.json") << "{ \"format\": ";
  const MergeRun r = Merge((dir_ / "p").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("project.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "p" / "registration.json"));
  EXPECT_FALSE(fs::exists(dir_ / "p" / "model.ply"));
}

TEST_F(MergeCli, AnOutOfRangeOptionIsExit2) {
  fs::create_directories(dir_ / "p");
  EXPECT_EQ(Merge((dir_ / "p").string() + " --color-weight 1.5", dir_).exit_code, 2);
  EXPECT_EQ(Merge((dir_ / "p").string() + " --mesh-voxel 0", dir_).exit_code, 2);
}

}  // namespace
