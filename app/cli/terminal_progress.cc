#include "app/cli/terminal_progress.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace colorscan::app::cli {
namespace {

std::atomic<core::Progress*> g_progress{nullptr};
std::atomic<bool> g_signalled{false};

extern "C" void OnSignal(int) {
  g_signalled = true;
  if (core::Progress* p = g_progress.load()) p->RequestCancel();
}

}  // namespace

TerminalProgress::TerminalProgress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO)) {}

TerminalProgress::~TerminalProgress() {
  if (enabled_) std::fputs("\n", stderr);
}

void TerminalProgress::Report(const std::string& stage, std::size_t done, std::size_t total) {
  if (!enabled_) return;
  // Throttled: a hot loop pays one clock read.
  const auto now = std::chrono::steady_clock::now();
  if (done != total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const int width = 30;
  const int filled = total ? int(width * done / total) : 0;
  std::fprintf(stderr, "\r%-14s [%.*s%*s] %zu/%zu ", stage.c_str(), filled, "##############################",
               width - filled, "", done, total);
  std::fflush(stderr);
}

CancelOnSignal::CancelOnSignal(core::Progress& progress) {
  g_progress = &progress;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

CancelOnSignal::~CancelOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  g_progress = nullptr;
}

bool CancelOnSignal::Signalled() { return g_signalled; }

}  // namespace colorscan::app::cli
