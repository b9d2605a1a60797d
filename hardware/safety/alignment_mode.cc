#include "hardware/safety/alignment_mode.h"

#include <thread>

#include "core/common/errors.h"
#include "hardware/laser_off_guard.h"

namespace colorscan::hw {

void AlignmentOptions::Validate() const {
  if (!confirmed)
    throw core::InputError("alignment mode turns the laser on continuously: it needs explicit confirmation");
  if (duration < std::chrono::milliseconds(1) || duration > std::chrono::minutes(10))
    throw core::InputError("alignment duration: expected 1 ms to 10 minutes");
}

AlignmentEnd RunAlignmentMode(Laser& laser, const AlignmentOptions& options, core::Progress& progress) {
  options.Validate();
  const LaserOffGuard off(laser);
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + options.duration;
  laser.SetOn(true);
  const auto total_s = std::size_t(std::chrono::duration_cast<std::chrono::seconds>(options.duration).count());
  while (std::chrono::steady_clock::now() < end) {
    if (progress.IsCancelRequested()) return AlignmentEnd::kCancelled;
    const auto elapsed = std::chrono::steady_clock::now() - start;
    progress.Report("ALIGNMENT: LASER ON", std::size_t(std::chrono::duration_cast<std::chrono::seconds>(elapsed).count()),
                    total_s);
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(std::chrono::milliseconds(20),
                                                                                end - std::chrono::steady_clock::now()));
  }
  return AlignmentEnd::kTimeout;
}

}  // namespace colorscan::hw
