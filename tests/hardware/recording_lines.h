#pragma once
// A recording fake behind the GPIO seam: a virtual clock (sleeping only advances it) and lines
// that log every change with its time, so step timing, ramps, homing and safety can be
// checked exactly. Inputs read a function the test supplies (a switch that closes at a
// position, an interlock the test opens).

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hardware/gpio/gpio_lines.h"

namespace colorscan::hw::gpio::testing {

class VirtualClock final : public Clock {
 public:
  std::int64_t NowUs() override { return now_us_; }
  void SleepUs(std::int64_t us) override {
    if (us > 0) now_us_ += us;
  }

 private:
  std::int64_t now_us_ = 0;
};

struct LineEvent {
  std::int64_t time_us;
  std::string role;
  bool active;
};

class RecordingLines final : public LineProvider {
 public:
  explicit RecordingLines(std::shared_ptr<VirtualClock> clock) : clock_(std::move(clock)) {}

  std::unique_ptr<OutputLine> Output(const LineSpec& spec, bool initially_active) override {
    Log(spec.role, initially_active);
    return std::make_unique<Out>(this, spec.role);
  }
  std::unique_ptr<InputLine> Input(const LineSpec& spec) override {
    return std::make_unique<In>(this, spec.role);
  }

  // What an input line reads; unset inputs read inactive.
  void SetInput(const std::string& role, std::function<bool()> read) { inputs_[role] = std::move(read); }

  const std::vector<LineEvent>& events() const { return events_; }
  // The last value written to a line (false if never written).
  bool Value(const std::string& role) const {
    for (auto it = events_.rbegin(); it != events_.rend(); ++it)
      if (it->role == role) return it->active;
    return false;
  }
  // Times of the line's rising edges (inactive to active).
  std::vector<std::int64_t> RisingEdgesUs(const std::string& role) const {
    std::vector<std::int64_t> times;
    bool last = false;
    for (const LineEvent& e : events_) {
      if (e.role != role) continue;
      if (e.active && !last) times.push_back(e.time_us);
      last = e.active;
    }
    return times;
  }

 private:
  struct Out final : OutputLine {
    Out(RecordingLines* owner, std::string role) : owner_(owner), role_(std::move(role)) {}
    void Set(bool active) override { owner_->Log(role_, active); }
    RecordingLines* owner_;
    std::string role_;
  };
  struct In final : InputLine {
    In(RecordingLines* owner, std::string role) : owner_(owner), role_(std::move(role)) {}
    bool Get() override {
      auto it = owner_->inputs_.find(role_);
      return it != owner_->inputs_.end() && it->second();
    }
    RecordingLines* owner_;
    std::string role_;
  };
  void Log(const std::string& role, bool active) { events_.push_back({clock_->NowUs(), role, active}); }

  std::shared_ptr<VirtualClock> clock_;
  std::vector<LineEvent> events_;
  std::map<std::string, std::function<bool()>> inputs_;
};

}  // namespace colorscan::hw::gpio::testing
