#pragma once
// colorscan-cli as its own process, for the tests that meet it as a user does (test_cli,
// test_cli_hardware, test_cli_faults, test_bad_input): a folder of the test's own, the command
// run with its exit code and what it printed. The test target defines COLORSCAN_CLI (the path
// of the built colorscan-cli).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#ifndef COLORSCAN_CLI
#error "the test target must define COLORSCAN_CLI (target_compile_definitions)"
#endif

namespace colorscan::testing {

struct CliRun {
  int exit_code = -1;  // the exit status, or 128 + the signal that killed it (as a shell says)
  bool killed_by_signal = false;
  std::string out, err;
};

// TEMP/PREFIX_PID_TEST, empty: tests of one executable and of several run in parallel.
inline std::filesystem::path MakeTestFolder(const std::string& prefix) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = test ? test->name() : "suite";
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              (prefix + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline CliRun FromWaitStatus(int status, const std::filesystem::path& out, const std::filesystem::path& err) {
  CliRun run;
  run.killed_by_signal = WIFSIGNALED(status);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : run.killed_by_signal ? 128 + WTERMSIG(status) : -1;
  run.out = ReadText(out);
  run.err = ReadText(err);
  return run;
}

// `ENV colorscan-cli ARGUMENTS` through /bin/sh (ARGUMENTS may quote and redirect); stdout and
// stderr go to DIR/stdout.txt and DIR/stderr.txt. stdin is /dev/null: no operator answers, so a
// command that waited for one would hang the test until its timeout instead of passing.
inline CliRun RunCli(const std::filesystem::path& dir, const std::string& arguments, const std::string& env = "") {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = env + " " + COLORSCAN_CLI + " " + arguments + " < /dev/null > " + out.string() +
                              " 2> " + err.string();
  const int status = std::system(command.c_str());
  // std::system reports a shell killed by a signal like a child's wait status.
  return FromWaitStatus(status, out, err);
}

// colorscan-cli with these arguments, no shell; a `file_size_limit_bytes` > 0 is set on the
// child as RLIMIT_FSIZE, so any file it writes stops growing there, as on a full disk.
inline CliRun RunCliArgs(const std::filesystem::path& dir, std::vector<std::string> arguments,
                         rlim_t file_size_limit_bytes = 0) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  arguments.insert(arguments.begin(), COLORSCAN_CLI);
  std::vector<char*> argv;
  for (auto& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in_fd = ::open("/dev/null", O_RDONLY);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    if (file_size_limit_bytes > 0) {
      const rlimit limit{file_size_limit_bytes, file_size_limit_bytes};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return {};
  return FromWaitStatus(status, out, err);
}

// `colorscan-cli ARGUMENTS > OUT 2> ERR` started without waiting, for a test that signals it;
// the pid is colorscan-cli's own (the shell execs it). -1 if it could not be started.
inline pid_t StartCli(const std::string& arguments, const std::filesystem::path& out, const std::filesystem::path& err) {
  const std::string command = std::string("exec ") + COLORSCAN_CLI + " " + arguments + " < /dev/null > " +
                              out.string() + " 2> " + err.string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

}  // namespace colorscan::testing
