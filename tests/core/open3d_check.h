#pragma once
// Another program's reading of a written mesh: /usr/bin/python3 with Debian's python3-open3d.

#include <cstdio>
#include <string>

namespace colorscan::testing_support {

// Runs a Python script (no single quotes in it) and returns what it printed (stdout and stderr).
inline std::string RunPython(const std::string& script) {
  std::string out;
  FILE* pipe = ::popen(("/usr/bin/python3 -c '" + script + "' 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  ::pclose(pipe);
  return out;
}

}  // namespace colorscan::testing_support
