// libFuzzer target for the pcd reader (docs/fuzzing.md): any input must be read or refused
// with an InputError; a crash, a sanitizer report, another exception (std::bad_alloc from an
// unbounded allocation) or a hang is a fault.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/common/errors.h"
#include "core/io/pcd.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    colorscan::core::ReadPcdBytes(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pcd");
  } catch (const colorscan::core::InputError&) {
  }
  return 0;
}
