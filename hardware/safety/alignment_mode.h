#pragma once
// The one exception to "the laser is off unless a laser picture is being taken": the service
// alignment mode, laser on to focus and align it (docs ARCHITECTURE.md). It needs an explicit
// confirmation, reports that the laser is on, and switches it off by itself after a timeout,
// on cancel, and on every way out.

#include <chrono>
#include <functional>
#include <string>

#include "core/common/progress.h"
#include "hardware/devices.h"

namespace colorscan::hw {

struct AlignmentOptions {
  bool confirmed = false;                  // the operator confirmed (eye protection, beam path clear)
  std::chrono::milliseconds duration{60000};  // laser on at most this long; 1 ms to 10 minutes
  void Validate() const;                   // core::InputError without confirmation or out of range
};

enum class AlignmentEnd { kTimeout, kCancelled };

// Laser on, then waits until the duration is over or progress is cancelled, reporting
// "ALIGNMENT: LASER ON" with the seconds elapsed; the laser is off when it returns or throws.
AlignmentEnd RunAlignmentMode(Laser& laser, const AlignmentOptions& options, core::Progress& progress);

}  // namespace colorscan::hw
