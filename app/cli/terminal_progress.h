#pragma once
// The CLI's progress: a one-line bar on stderr when it is a terminal (never when --quiet), and
// the cancel request that SIGINT/SIGTERM raise.

#include <chrono>
#include <string>

#include "core/common/progress.h"

namespace colorscan::app::cli {

class TerminalProgress final : public core::Progress {
 public:
  explicit TerminalProgress(bool quiet);
  ~TerminalProgress() override;
  void Report(const std::string& stage, std::size_t done, std::size_t total) override;

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point last_draw_{};
};

// Routes SIGINT and SIGTERM to progress.RequestCancel() (the work stops at its next safe
// point, the laser off) until the returned guard is destroyed.
class CancelOnSignal {
 public:
  explicit CancelOnSignal(core::Progress& progress);
  ~CancelOnSignal();
  static bool Signalled();
};

}  // namespace colorscan::app::cli
