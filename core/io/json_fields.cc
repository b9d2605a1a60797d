#include "core/io/json_fields.h"

namespace colorscan::core {

Json JsonFields::Parse(const std::string& text) const {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(source_ + ": invalid JSON: " + e.what());
  }
}

const Json& JsonFields::Get(const Json& object, const std::string& key, const std::string& path) const {
  if (!object.is_object()) Fail(path.empty() ? "(top level)" : path, "an object");
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(source_ + ": missing required field '" + Join(path, key) + "'");
  return *it;
}

double JsonFields::Number(const Json& value, const std::string& path) const {
  if (!value.is_number()) Fail(path, "a number");
  const double number = value.get<double>();
  if (!std::isfinite(number)) Fail(path, "a finite number");
  return number;
}

double JsonFields::NumberIn(const Json& value, const std::string& path, double min, double max) const {
  const double number = Number(value, path);
  if (number < min || number > max)
    Fail(path, "a number from " + nlohmann::json(min).dump() + " to " + nlohmann::json(max).dump() +
                   " (got " + value.dump() + ")");
  return number;
}

int JsonFields::Integer(const Json& value, const std::string& path, int min, int max) const {
  if (!value.is_number_integer()) Fail(path, "an integer");
  const auto number = value.get<long long>();
  if (number < min || number > max)
    Fail(path, "an integer from " + std::to_string(min) + " to " + std::to_string(max) + " (got " + value.dump() + ")");
  return static_cast<int>(number);
}

bool JsonFields::Bool(const Json& value, const std::string& path) const {
  if (!value.is_boolean()) Fail(path, "true or false");
  return value.get<bool>();
}

std::string JsonFields::String(const Json& value, const std::string& path) const {
  if (!value.is_string()) Fail(path, "a string");
  return value.get<std::string>();
}

std::vector<double> JsonFields::Numbers(const Json& value, const std::string& path, std::size_t count) const {
  if (!value.is_array() || (count && value.size() != count))
    Fail(path, count ? "an array of " + std::to_string(count) + " numbers" : "an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) out.push_back(Number(value[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

void JsonFields::Fail(const std::string& path, const std::string& expected) const {
  throw InputError(source_ + ": field '" + path + "' must be " + expected);
}

Json ToJson(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (int r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

void CheckKnownKeys(const JsonFields& f, const Json& object, const std::string& path,
                    const std::set<std::string>& known) {
  if (!object.is_object()) f.Fail(path, "an object");
  for (const auto& [key, value] : object.items())
    if (!known.count(key)) f.Fail(JsonFields::Join(path, key), "one of the known fields (this one is unknown)");
}

int IntegerOr(const JsonFields& f, const Json& section, const std::string& path, const char* key, int fallback,
              int min, int max) {
  return section.contains(key) ? f.Integer(section[key], path + "." + key, min, max) : fallback;
}

double NumberOr(const JsonFields& f, const Json& section, const std::string& path, const char* key,
                double fallback, double min, double max) {
  return section.contains(key) ? f.NumberIn(section[key], path + "." + key, min, max) : fallback;
}

}  // namespace colorscan::core
