#include "core/calibration/target_file.h"

namespace colorscan::core {

Json ParseTargetFile(const JsonFields& f, const std::string& json_text) {
  Json root = f.Parse(json_text);
  if (f.String(f.Get(root, "format", ""), "format") != "colorscan-target") f.Fail("format", "\"colorscan-target\"");
  const int version = f.Integer(f.Get(root, "version", ""), "version", 0, 1000000);
  if (version > 1) f.Fail("version", "1 (this file is version " + std::to_string(version) + ", from a newer colorscan)");
  if (version < 1) f.Fail("version", "1");
  return root;
}

void FailOnProblem(const JsonFields& f, const std::string& problem) {
  if (problem.empty()) return;
  const auto colon = problem.find(':');
  f.Fail(problem.substr(0, colon), problem.substr(colon + 2));
}

}  // namespace colorscan::core
