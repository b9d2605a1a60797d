// Recovery from a real crash: a colorscan-cli scan is killed with SIGKILL (no handler runs,
// as in a power cut) twice at different moments mid-scan; each time the project opens with
// every completed frame intact and nothing torn, and `scan --resume` carries on until all
// planned frames are scanned, each on the true surface of its own object pose.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/project/recovery.h"
#include "core/io/ply.h"

extern char** environ;

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr int kFrames = 4;

pid_t Spawn(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::size_t ListedFrames(const std::string& project) {
  try {
    return ReadManifest(project).frames.size();
  } catch (const std::exception&) {
    return 0;  // not written yet
  }
}

// Kills `pid` with SIGKILL `delay` after the project lists more than `frames` frames.
void KillAfterFrame(pid_t pid, const std::string& project, std::size_t frames, std::chrono::milliseconds delay) {
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (ListedFrames(project) <= frames && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
  std::this_thread::sleep_for(delay);
  kill(pid, SIGKILL);
  EXPECT_EQ(Wait(pid), -SIGKILL) << "the scan ended before it could be killed";
}

void ExpectProjectOpensWhole(const std::string& project) {
  const RecoveryReport r = RecoverProject(project);  // throws on damage
  for (const FrameRecord& f : r.manifest.frames) {
    EXPECT_EQ(core::ReadPly(project + "/" + f.file).size(), f.points) << f.file;
    EXPECT_TRUE(fs::exists(project + "/" + f.raw_file)) << f.raw_file;
  }
  for (const auto& e : fs::recursive_directory_iterator(project))
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos) << e.path();
}

TEST(KillAndResume, AScanKilledTwiceMidFrameIsResumedToTheEnd) {
  const std::string project = (fs::temp_directory_path() / ("colorscan_kill_" + std::to_string(getpid()))).string();
  fs::remove_all(project);
  const std::string frames = std::to_string(kFrames);

  pid_t scan = Spawn({COLORSCAN_CLI, "scan", "--rig", "sim:ideal", "--frames", frames, "--stride", "8", "--keep-raw", "--quiet",
                      "--out", project});
  ASSERT_GT(scan, 0);
  KillAfterFrame(scan, project, 0, 300ms);  // in the middle of frame 1's sweep
  const std::size_t after_first_kill = ListedFrames(project);
  EXPECT_GE(after_first_kill, 1u);
  EXPECT_LT(after_first_kill, std::size_t(kFrames));
  ExpectProjectOpensWhole(project);

  scan = Spawn({COLORSCAN_CLI, "scan", "--resume", project, "--quiet"});
  ASSERT_GT(scan, 0);
  KillAfterFrame(scan, project, after_first_kill, 1100ms);
  ExpectProjectOpensWhole(project);

  scan = Spawn({COLORSCAN_CLI, "scan", "--resume", project, "--quiet"});
  ASSERT_EQ(Wait(scan), 0);
  const ProjectManifest m = ReadManifest(project);
  ASSERT_EQ(m.frames.size(), std::size_t(kFrames));
  const GroundTruth truth = ReadGroundTruth(project + "/ground_truth");
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_EQ(m.frames[i].index, i);
    const core::PointCloud frame = core::ReadPly(project + "/" + m.frames[i].file);
    EXPECT_GT(frame.size(), 5000u) << i;
    // Each resumed frame was scanned with the object where the plan put it for that frame.
    EXPECT_LE(MeasureFrame(frame, truth, i).surface_rms_mm, 0.05) << "frame " << i;
  }
  // A resume of a finished scan does nothing and says so.
  scan = Spawn({COLORSCAN_CLI, "scan", "--resume", project, "--quiet"});
  EXPECT_EQ(Wait(scan), 0);
  EXPECT_EQ(ReadManifest(project).frames.size(), std::size_t(kFrames));
  fs::remove_all(project);
}

}  // namespace
}  // namespace colorscan::app
