// The session log and `colorscan-cli support-bundle` (docs/reliability.md, "Logs and support
// bundle"): a real scan writes what the rig did into the project's log; the bundle packs it with
// the manifest, calibration, rig and versions into a .tar.gz that `tar` itself lists and unpacks.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/io/atomic_file.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string out, err;
};

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class SupportBundle : public ::testing::Test {
 protected:
  // One scanned project for the suite: 1 frame, every 16th laser step.
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("colorscan_bundle_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    scan_ = new CliRun(Shell(std::string(COLORSCAN_CLI) + " scan --rig sim --frames 1 --stride 16 --quiet --out " +
                          Project()));
  }
  static void TearDownTestSuite() {
    delete scan_;
    fs::remove_all(root_);
  }
  // Runs a command with the standard log folder inside the test's folder.
  static CliRun Shell(const std::string& command) {
    const std::string out = (root_ / "stdout.txt").string(), err = (root_ / "stderr.txt").string();
    const std::string line = "COLORSCAN_LOG_DIR=" + LogDir() + " " + command + " > " + out + " 2> " + err;
    const int status = std::system(line.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Read(out), Read(err)};
  }
  static std::string Project() { return (root_ / "project").string(); }
  static std::string LogDir() { return (root_ / "logs").string(); }
  static std::string ProjectLog() {
    for (const auto& entry : fs::directory_iterator(Project() + "/logs")) return Read(entry.path());
    return "";
  }

  static fs::path root_;
  static CliRun* scan_;
};

fs::path SupportBundle::root_;
CliRun* SupportBundle::scan_ = nullptr;

TEST_F(SupportBundle, TheScansLogSaysWhatTheRigDid) {
  ASSERT_EQ(scan_->exit_code, 0) << scan_->err;
  const std::string log = ProjectLog();
  for (const char* line : {"command: colorscan-cli scan --rig sim", "rig sim-default opened: camera",
                           "filter closed", "laser on", "laser off", "stepper at step 0", "stepper at step 384",
                           "camera: picture", "frame 0 saved: frames/frame_000.ply", "exit 0"})
    EXPECT_TRUE(Contains(log, line)) << "the log lacks: " << line << "\n" << log.substr(0, 2000);
  // The laser is switched once per laser picture: 25 pictures at stride 16 of 390 steps.
  std::size_t on = 0;
  for (std::size_t at = log.find(" laser on"); at != std::string::npos; at = log.find(" laser on", at + 1)) ++on;
  EXPECT_EQ(on, 25u);
}

TEST_F(SupportBundle, AnErrorIsLoggedInTheStandardFolderAndNothingIsWritten) {
  const std::string out = (root_ / "never").string();
  const CliRun r = Shell(std::string(COLORSCAN_CLI) + " scan --calibration " + (root_ / "no_such_cal.json").string() +
                      " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  bool found = false;
  for (const auto& entry : fs::directory_iterator(LogDir())) {
    const std::string log = Read(entry.path());
    if (Contains(log, "no_such_cal.json") && Contains(log, "exit 2")) found = Contains(log, "ERROR") || Contains(log, "error");
  }
  EXPECT_TRUE(found) << "no session log in " << LogDir() << " names the error and exit 2";
}

TEST_F(SupportBundle, TarListsAndUnpacksTheBundle) {
  ASSERT_EQ(scan_->exit_code, 0) << scan_->err;
  const std::string bundle = (root_ / "bundle.tar.gz").string();
  const CliRun made = Shell(std::string(COLORSCAN_CLI) + " support-bundle " + Project() + " --out " + bundle);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const CliRun listed = Shell("tar tzf " + bundle);
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  for (const char* entry : {"colorscan-support-project/project/project.json", "colorscan-support-project/project/calibration.json",
                            "colorscan-support-project/rig/sim-default.json", "colorscan-support-project/logs/colorscan-cli-",
                            "colorscan-support-project/versions.txt", "colorscan-support-project/README.txt"})
    EXPECT_TRUE(Contains(listed.out, entry)) << entry << " not in\n" << listed.out;

  const fs::path unpacked = root_ / "unpacked";
  fs::create_directories(unpacked);
  ASSERT_EQ(Shell("tar xzf " + bundle + " -C " + unpacked.string()).exit_code, 0);
  const fs::path top = unpacked / "colorscan-support-project";
  EXPECT_EQ(Read(top / "project/project.json"), Read(Project() + "/project.json"));
  EXPECT_EQ(Read(top / "project/calibration.json"), Read(Project() + "/calibration.json"));
  const std::string versions = Read(top / "versions.txt");
  for (const char* line : {"colorscan: 0.", "OpenCV: 4.", "Eigen: 3.", "Aravis: 0.8.", "libgpiod: 1.", "Embree: 3.",
                           "spdlog: 1.", "zlib: 1.", "kernel: Linux", "os: "})
    EXPECT_TRUE(Contains(versions, line)) << line << " not in\n" << versions;
  // The bundle's own session came after it was packed: the scan's log is whole in it.
  for (const auto& entry : fs::directory_iterator(top / "logs"))
    EXPECT_TRUE(Contains(Read(entry.path()), "frame 0 saved")) << entry.path();
}

TEST_F(SupportBundle, BadInputIsRefusedAndNothingIsOverwritten) {
  const std::string cli = COLORSCAN_CLI;
  CliRun r = Shell(cli + " support-bundle " + (root_ / "no_such_project").string() + " --out " + (root_ / "a.tar.gz").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "no_such_project: no such folder")) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "a.tar.gz"));

  fs::create_directories(root_ / "not_a_project");
  r = Shell(cli + " support-bundle " + (root_ / "not_a_project").string() + " --out " + (root_ / "a.tar.gz").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "project.json")) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "a.tar.gz"));

  const std::string existing = (root_ / "existing.tar.gz").string();
  colorscan::core::WriteFileAtomically(existing, "keep me");
  r = Shell(cli + " support-bundle " + Project() + " --out " + existing);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--force")) << r.err;
  EXPECT_EQ(Read(existing), "keep me");
}

}  // namespace
