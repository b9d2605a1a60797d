#pragma once
// Progress and cancellation for long work in core and app, without threads or Qt knowing about
// each other (the CLI draws a terminal bar, ui/ turns it into Qt signals).

#include <atomic>
#include <cstddef>
#include <string>

namespace colorscan::core {

class Progress {
 public:
  virtual ~Progress() = default;
  // A stage ("laser sweep", "frame 3/16") with `done` of `total` units finished.
  virtual void Report(const std::string& stage, std::size_t done, std::size_t total) = 0;
  // Polled between units of work; true asks the work to stop at the next safe point.
  bool IsCancelRequested() const { return cancel_requested_.load(std::memory_order_relaxed); }
  void RequestCancel() { cancel_requested_.store(true, std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancel_requested_{false};
};

// Reports nothing; never cancels unless asked to.
class SilentProgress final : public Progress {
 public:
  void Report(const std::string&, std::size_t, std::size_t) override {}
};

}  // namespace colorscan::core
