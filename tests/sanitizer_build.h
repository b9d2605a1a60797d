#pragma once
// Whether this test binary is built with AddressSanitizer or ThreadSanitizer (the asan and tsan
// presets, docs/reliability.md "Sanitizers"). Their slowdown (ASan about 2x, TSan 5-15x, more on
// a loaded machine) can make one simulated laser picture outlast the simulated rig's 2 s laser
// watchdog, so tests that scan the simulated rig in the controlling thread open it through
// SimRigSpec(): with the watchdog lengthened under a sanitizer, unchanged otherwise. The
// watchdog's own tests (test_laser_safety.cc) set their timeouts themselves.

#include <string>

namespace colorscan::testing_support {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif

// How much longer a test waits for a device under a sanitizer (for a picture from the fake GigE
// camera, say), and how much slower it lets a free-running camera send: the instrumented
// receiver is that much slower. Waits only get longer; what is asserted does not change.
inline constexpr int kSanitizerSlowdown = kSanitizerBuild ? 10 : 1;

// `spec` (sim, sim:ideal, sim:pebble, ...) with sim:watchdog_ms=60000 under a sanitizer.
inline std::string SimRigSpec(const std::string& spec) {
  return kSanitizerBuild ? spec + ":watchdog_ms=60000" : spec;
}

}  // namespace colorscan::testing_support
