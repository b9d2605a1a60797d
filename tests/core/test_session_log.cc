// The session log (core/log/session_log.h): silent until started; every line whole and in the
// file at once, from any thread (the laser watchdog logs from its own); a project's copy starts
// with the lines logged before it; its files are closed when it ends. Also runs under
// ThreadSanitizer (docs/reliability.md, "Sanitizers").
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "core/log/session_log.h"

namespace colorscan::core::log {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

int OpenFiles() {
  int count = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/fd")) ++count;
  return count;
}

class SessionLog : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("colorscan_session_log_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    EndSessionLog();
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(SessionLog, NothingIsWrittenBeforeASessionStarts) {
  Info("before any session");
  EXPECT_EQ(SessionLogPath(), "");
  EXPECT_EQ(AddProjectLog((dir_ / "project").string()), "");
  EXPECT_FALSE(fs::exists(dir_));
}

TEST_F(SessionLog, LinesFromManyThreadsArriveWholeAndAtOnce) {
  const std::string path = StartSessionLog("test", (dir_ / "logs").string());
  constexpr int kThreads = 4, kLines = 500;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([t] {
      for (int i = 0; i < kLines; ++i) (i % 2 ? Debug : Info)("thread " + std::to_string(t) + " line " + std::to_string(i) + " end");
    });
  for (auto& thread : threads) thread.join();
  const std::string text = Read(path);  // before EndSessionLog: every line is flushed as written
  std::istringstream lines(text);
  int whole = 0;
  for (std::string line; std::getline(lines, line);) whole += line.find(" end") == line.size() - 4;
  EXPECT_EQ(whole, kThreads * kLines);
  EXPECT_NE(text.find("thread 3 line 499 end"), std::string::npos);
}

TEST_F(SessionLog, AProjectsCopyStartsWithTheEarlierLinesAndOnlyOneProjectStaysOpen) {
  const int files_before = OpenFiles();
  StartSessionLog("test", (dir_ / "logs").string());
  Error("before the project");
  const std::string first = AddProjectLog((dir_ / "p1").string());
  Warn("in the first project");
  const std::string second = AddProjectLog((dir_ / "p2").string());
  Info("in the second project");
  EXPECT_EQ(OpenFiles(), files_before + 2) << "the session's file and the current project's";
  const std::string p1 = Read(first), p2 = Read(second);
  EXPECT_NE(p1.find(" error ["), std::string::npos) << p1;  // the level of each line
  EXPECT_NE(p1.find("before the project"), std::string::npos) << p1;
  EXPECT_NE(p1.find("in the first project"), std::string::npos);
  EXPECT_EQ(p1.find("in the second project"), std::string::npos) << "the first project's file was left open";
  EXPECT_NE(p2.find("before the project"), std::string::npos);
  EXPECT_NE(p2.find("in the second project"), std::string::npos);
  EndSessionLog();
  EXPECT_EQ(OpenFiles(), files_before);
  Info("after the end");
  EXPECT_EQ(Read(second).find("after the end"), std::string::npos);
}

TEST_F(SessionLog, AFolderThatCannotBeCreatedIsNamed) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "a_file") << "x";
  try {
    StartSessionLog("test", (dir_ / "a_file" / "logs").string());
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("a_file/logs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace colorscan::core::log
