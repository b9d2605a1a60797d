// `colorscan-cli check` as users and scripts meet it: bad input named with exit 2 before the
// rig moves, an existing report never overwritten, and one quick check's report file.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

class CheckCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "colorscan_checkcli_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(const std::string& arguments, std::string* out = nullptr, std::string* err = nullptr) const {
    const std::string out_file = Path("stdout.txt"), err_file = Path("stderr.txt");
    const std::string command = std::string(COLORSCAN_CLI) + " " + arguments + " > " + out_file + " 2> " + err_file;
    const int status = std::system(command.c_str());
    if (out) *out = Read(out_file);
    if (err) *err = Read(err_file);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void Write(const std::string& name, const std::string& text) const { std::ofstream(Path(name)) << text; }
  fs::path dir_;
};

TEST_F(CheckCli, BadInputIsNamed) {
  std::string err;
  EXPECT_EQ(Run("check --rig sim:ideal --quiet", nullptr, &err), 2);  // the figurine: which artifact?
  EXPECT_NE(err.find("--artifact is required"), std::string::npos) << err;
  EXPECT_EQ(Run("check --rig sim:ideal:sphere-bar --artifact " + Path("none.json") + " --quiet", nullptr, &err), 2);
  EXPECT_NE(err.find("none.json"), std::string::npos) << err;
  Write("bad.json", R"({"format": "colorscan-artifact", "version": 1, "type": "sphere-bar",
                        "sphere_diameters_mm": [25, 25], "center_distance_mm": -3})");
  EXPECT_EQ(Run("check --rig sim:ideal:sphere-bar --artifact " + Path("bad.json") + " --quiet", nullptr, &err), 2);
  EXPECT_NE(err.find("center_distance_mm"), std::string::npos) << err;
  EXPECT_EQ(Run("check --rig sim:ideal:sphere-bar --calibration " + Path("missing.json") + " --quiet", nullptr, &err), 2);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_EQ(Run("check --rig sim:ideal:sphere-bar --positions 0 --quiet", nullptr, &err), 2);
}

TEST_F(CheckCli, AnExistingReportIsKept) {
  Write("report.json", "mine\n");
  std::string err;
  EXPECT_EQ(Run("check --rig sim:ideal:sphere-bar --out " + Path("report.json") + " --quiet", nullptr, &err), 2);
  EXPECT_NE(err.find("--force"), std::string::npos) << err;
  EXPECT_EQ(Read(Path("report.json")), "mine\n");
}

TEST_F(CheckCli, AQuickCheckPrintsAndWritesTheFigures) {
  std::string out;
  ASSERT_EQ(Run("check --rig sim:ideal:sphere-bar --positions 1 --stride 4 --quiet --out " + Path("report.json"), &out),
            0)
      << out;
  for (const char* figure : {"PF (probing error form)", "PS (probing error size)", "SD (sphere-spacing error)"})
    EXPECT_NE(out.find(figure), std::string::npos) << out;
  EXPECT_NE(out.find("check: passed"), std::string::npos) << out;
  const nlohmann::json report = nlohmann::json::parse(Read(Path("report.json")));
  EXPECT_EQ(report["format"], "colorscan-check");
  EXPECT_EQ(report["positions"].size(), 1u);
  EXPECT_TRUE(report["passed"].get<bool>());
  EXPECT_LT(std::abs(report["figures"]["SD"]["value_mm"].get<double>()), 0.1);
  EXPECT_EQ(report["figures"]["SD"]["mpe_mm"].get<double>(), 0.10);
  EXPECT_EQ(report["figures"]["SD"]["limit_source"], "rig sim-ideal");
}

// sim with speckle is judged by its own limits (sim-default.json's check_limits, from its
// speckle limit): the plate's flatness, widened by speckle past sim:ideal's 0.10 mm, passes
// the rig's 0.40 mm. One position, every 4th laser step.
TEST_F(CheckCli, TheSpeckledRigIsJudgedByItsOwnLimits) {
  std::string out;
  const int code = Run("check --rig sim:flat-plate --positions 1 --stride 4 --quiet --out " + Path("report.json"), &out);
  std::cout << out;
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json report = nlohmann::json::parse(Read(Path("report.json")));
  EXPECT_EQ(report["figures"]["F"]["mpe_mm"].get<double>(), 0.40);
  EXPECT_EQ(report["figures"]["F"]["limit_source"], "rig sim-default");
  EXPECT_GT(report["figures"]["F"]["value_mm"].get<double>(), 0.10);
  EXPECT_NE(out.find("limit 0.4 mm (rig sim-default): pass"), std::string::npos) << out;
}

}  // namespace
