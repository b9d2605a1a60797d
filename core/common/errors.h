#pragma once
// The one way colorscan fails (docs/errors.md):
//  - InputError: bad usage or bad input (a file, a field, a value). Nothing has been changed.
//    The message names the file/field and what was expected. The CLI exits with 2.
//  - RuntimeError: the work could not be done (device lost, did not converge). The message says
//    what failed and what was kept. The CLI exits with 1.
// Expected, recoverable outcomes inside an algorithm (no line in a row, a camera timeout that a
// retry may fix) are returned as values, not thrown.

#include <stdexcept>
#include <string>

namespace colorscan::core {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace colorscan::core
