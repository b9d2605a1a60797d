#pragma once
// Reading JSON files field by field, with every failure an InputError that names the file,
// the field (as a dotted path) and what was expected. Include only from .cc files: it pulls in
// nlohmann/json.

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/common/errors.h"

namespace colorscan::core {

using Json = nlohmann::json;

class JsonFields {
 public:
  explicit JsonFields(std::string source) : source_(std::move(source)) {}

  // Parses text; a syntax error names the source and the position.
  Json Parse(const std::string& text) const;

  const Json& Get(const Json& object, const std::string& key, const std::string& path) const;
  bool Has(const Json& object, const std::string& key) const { return object.is_object() && object.contains(key); }

  double Number(const Json& value, const std::string& path) const;
  // A number within [min, max].
  double NumberIn(const Json& value, const std::string& path, double min, double max) const;
  int Integer(const Json& value, const std::string& path, int min, int max) const;
  bool Bool(const Json& value, const std::string& path) const;
  std::string String(const Json& value, const std::string& path) const;
  std::vector<double> Numbers(const Json& value, const std::string& path, std::size_t count) const;

  template <int R, int C>
  Eigen::Matrix<double, R, C> Matrix(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != R)
      Fail(path, "a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
    Eigen::Matrix<double, R, C> m;
    for (int r = 0; r < R; ++r) {
      const auto row = Numbers(value[r], path + "[" + std::to_string(r) + "]", C);
      for (int c = 0; c < C; ++c) m(r, c) = row[c];
    }
    return m;
  }

  [[noreturn]] void Fail(const std::string& path, const std::string& expected) const;
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string source_;
};

Json ToJson(const Eigen::MatrixXd& matrix);  // rows of numbers

// The readers of versioned files with optional fields (the rig files, hardware/rig_config.cc and
// hardware/sim/sim_rig_config.cc). A field of this version is either known or refused: a typo
// must not silently fall back to a default.
void CheckKnownKeys(const JsonFields& f, const Json& object, const std::string& path,
                    const std::set<std::string>& known);
// section[key] within [min, max] when present, else `fallback`; the error names path.key.
int IntegerOr(const JsonFields& f, const Json& section, const std::string& path, const char* key, int fallback,
              int min, int max);
double NumberOr(const JsonFields& f, const Json& section, const std::string& path, const char* key,
                double fallback, double min, double max);

}  // namespace colorscan::core
