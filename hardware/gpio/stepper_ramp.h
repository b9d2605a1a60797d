#pragma once
// The timing of a stepper move: a trapezoidal ramp (constant acceleration from the start rate
// up to the maximum rate, cruise, and the mirror image down), so the motor neither stalls on
// starting nor overshoots on stopping.

#include <cstdint>
#include <string>
#include <vector>

namespace colorscan::hw::gpio {

struct RampOptions {
  double start_rate_hz = 200;     // steps per second the motor can start and stop at, > 0
  double max_rate_hz = 2000;      // cruise rate, >= start_rate_hz
  double accel_hz_per_s = 8000;   // steps per second gained per second, > 0

  void Validate(const std::string& prefix) const;  // names the bad field
};

// The time from each of `steps` step pulses to the next (the last: to the end of the move), in
// microseconds. With constant acceleration a the rate after i steps is sqrt(v0^2 + 2 a i)
// (v^2 = v0^2 + 2 a s), capped at the maximum rate, and the deceleration mirrors the
// acceleration from the end of the move.
std::vector<std::int64_t> StepIntervalsUs(int steps, const RampOptions& ramp);

}  // namespace colorscan::hw::gpio
