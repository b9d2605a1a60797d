#include "hardware/gpio/stepper_ramp.h"

#include <algorithm>
#include <cmath>

#include "core/common/errors.h"

namespace colorscan::hw::gpio {

void RampOptions::Validate(const std::string& prefix) const {
  if (!(start_rate_hz > 0 && start_rate_hz <= 1e6))
    throw core::InputError(prefix + ".start_rate_hz: expected more than 0 and at most 1000000");
  if (!(max_rate_hz >= start_rate_hz && max_rate_hz <= 1e6))
    throw core::InputError(prefix + ".max_rate_hz: expected from start_rate_hz to 1000000");
  if (!(accel_hz_per_s > 0 && accel_hz_per_s <= 1e9))
    throw core::InputError(prefix + ".accel_hz_per_s: expected more than 0");
}

std::vector<std::int64_t> StepIntervalsUs(int steps, const RampOptions& ramp) {
  std::vector<std::int64_t> intervals;
  intervals.reserve(std::size_t(std::max(0, steps)));
  const double v0_sq = ramp.start_rate_hz * ramp.start_rate_hz;
  for (int i = 0; i < steps; ++i) {
    // Steps already taken since the start, and steps still to take after this one.
    const int from_start = i, to_end = steps - 1 - i;
    const double up = std::sqrt(v0_sq + 2 * ramp.accel_hz_per_s * from_start);
    const double down = std::sqrt(v0_sq + 2 * ramp.accel_hz_per_s * to_end);
    const double rate = std::min({up, down, ramp.max_rate_hz});
    intervals.push_back(std::int64_t(std::llround(1e6 / rate)));
  }
  return intervals;
}

}  // namespace colorscan::hw::gpio
