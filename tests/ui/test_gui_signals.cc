// SIGTERM and SIGINT end the workstation cleanly (docs/reliability.md, "Laser and motion
// safety"): colorscan is started as its own process in the service alignment mode on the
// simulated rig, whose laser writes every switch to a log file; once the log shows the laser
// on, the signal is sent. The process must exit with 130 and say so, and the laser's own
// record must end with "off". Run under Xvfb (the window needs an X server).
#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) last = line;
  return last;
}

class GuiSignals : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("colorscan_gui_signals_" + std::to_string(getpid()) + "_" +
                                        std::to_string(GetParam()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "config");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // colorscan with its settings in the test's folder and stderr to a file.
  pid_t StartGui(const std::vector<std::string>& arguments) {
    std::vector<std::string> env_strings;
    for (char** e = environ; *e != nullptr; ++e)
      if (std::strncmp(*e, "XDG_CONFIG_HOME=", 16) != 0) env_strings.emplace_back(*e);
    env_strings.push_back("XDG_CONFIG_HOME=" + (dir_ / "config").string());
    std::vector<char*> env, argv;
    for (auto& s : env_strings) env.push_back(s.data());
    env.push_back(nullptr);
    std::vector<std::string> args = arguments;
    args.insert(args.begin(), COLORSCAN_GUI);
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, Err().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data()) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
  }

  // The exit status (128 + signal when killed); -1 if it has not ended within `guard` (a hang).
  static int WaitForExit(pid_t pid, std::chrono::seconds guard) {
    const auto deadline = std::chrono::steady_clock::now() + guard;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return -1;
      }
      std::this_thread::sleep_for(50ms);
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  std::string Log() const { return (dir_ / "laser.log").string(); }
  std::string Err() const { return (dir_ / "stderr.txt").string(); }

  fs::path dir_;
};

TEST_P(GuiSignals, TheSignalInTheAlignmentModeTurnsTheLaserOffAndQuits) {
  const int signal_number = GetParam();
  const pid_t gui = StartGui({"--rig", "sim:laser_log=" + Log(), "--align", "600", "--confirm-laser"});
  ASSERT_GT(gui, 0);
  // The rig opens (seconds under load), then the alignment mode turns the laser on.
  const auto deadline = std::chrono::steady_clock::now() + 180s;
  while (LastLine(Log()) != "on" && std::chrono::steady_clock::now() < deadline) {
    if (waitpid(gui, nullptr, WNOHANG) == gui) FAIL() << "colorscan ended early: " << ReadText(Err());
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(LastLine(Log()), "on") << "the alignment mode never turned the laser on: " << ReadText(Err());

  ASSERT_EQ(kill(gui, signal_number), 0);
  EXPECT_EQ(WaitForExit(gui, 60s), 130) << ReadText(Err());
  EXPECT_EQ(LastLine(Log()), "off");
  EXPECT_NE(ReadText(Err()).find(std::string("stopped by SIG") + sigabbrev_np(signal_number) +
                                 ": the rig is closed, the laser is off"),
            std::string::npos)
      << ReadText(Err());
}

INSTANTIATE_TEST_SUITE_P(TermAndInt, GuiSignals, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& p) { return std::string(sigabbrev_np(p.param)); });

TEST(GuiArguments, AlignWithoutConfirmationIsRefusedBeforeAnyWindow) {
  const std::string command = std::string(COLORSCAN_GUI) + " --align 10 > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2);
}

}  // namespace
