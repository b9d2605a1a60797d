#pragma once
// The line-level seam of the GPIO backend: devices (laser, steppers, filter) drive named lines
// through these small interfaces, so their logic (timing, ramps, homing, safety) runs the same
// on libgpiod (libgpiod_lines.h) and on a recording fake in the tests. A Clock seam makes the
// step timing testable without sleeping.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

namespace colorscan::hw::gpio {

// One GPIO line of the rig config: {"chip": "gpiochip0", "line": 17, "active_low": false}.
struct LineSpec {
  std::string chip;        // a name ("gpiochip0"), a path ("/dev/gpiochip0") or a label
  int offset = -1;         // the line's offset on that chip; -1: not configured
  bool active_low = false; // the electrical level is inverted (active = low)
  std::string role;        // what it is for, in messages: "laser.enable"

  bool configured() const { return offset >= 0; }
};

class OutputLine {
 public:
  virtual ~OutputLine() = default;
  virtual void Set(bool active) = 0;  // logical value; active_low is applied below the seam
};

class InputLine {
 public:
  virtual ~InputLine() = default;
  virtual bool Get() = 0;  // logical value
};

// Opens lines; a missing chip or line is a core::InputError naming the role, chip and offset.
class LineProvider {
 public:
  virtual ~LineProvider() = default;
  virtual std::unique_ptr<OutputLine> Output(const LineSpec& spec, bool initially_active) = 0;
  virtual std::unique_ptr<InputLine> Input(const LineSpec& spec) = 0;
};

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t NowUs() = 0;
  virtual void SleepUs(std::int64_t us) = 0;
};

// steady_clock and a real sleep.
std::shared_ptr<Clock> SystemClock();

}  // namespace colorscan::hw::gpio
