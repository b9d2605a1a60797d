#pragma once
// Test fixture helper: runs colorscan-fake-camera (a GigE Vision camera on 127.0.0.1) as a
// child process, waits until it serves, and stops it; the child dies with the test process
// (PR_SET_PDEATHSIG) so a crashed test leaves nothing behind.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace colorscan::testing {

class FakeCameraProcess {
 public:
  FakeCameraProcess(const std::string& program, const std::string& serial) {
    int out[2];
    if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      ::dup2(out[1], STDOUT_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      ::execl(program.c_str(), program.c_str(), "--serial", serial.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(out[1]);
    // Ready when it says it serves (printed after the camera runs), within 10 s.
    std::string said;
    pollfd p{out[0], POLLIN, 0};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (said.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
      if (::poll(&p, 1, 100) > 0) {
        char buffer[256];
        const ssize_t n = ::read(out[0], buffer, sizeof buffer);
        if (n <= 0) break;
        said.append(buffer, std::size_t(n));
      }
    }
    ::close(out[0]);
    if (said.find("serving") == std::string::npos) {
      Stop();
      throw std::runtime_error("colorscan-fake-camera did not start (is UDP port 3956 on 127.0.0.1 taken?)");
    }
    // Aravis needs a moment after the socket is bound before discovery answers reliably.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ~FakeCameraProcess() { Stop(); }

  pid_t pid() const { return pid_; }
  void Kill() { Signal(SIGKILL); }

  // SIGINT, then SIGKILL after 5 s; always reaps the child.
  void Stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGINT);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (::waitpid(pid_, nullptr, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
  }

 private:
  void Signal(int signal) {
    if (pid_ > 0) ::kill(pid_, signal);
  }
  pid_t pid_ = -1;
};

}  // namespace colorscan::testing
