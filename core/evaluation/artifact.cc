#include "core/evaluation/artifact.h"

#include <filesystem>

#include "core/common/errors.h"
#include "core/evaluation/check_limits_json.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"

namespace colorscan::core {
namespace {

// resources/artifacts/*.json, compiled in so the binaries run from anywhere.
const char* const kSphereBarJson =
#include "sphere_bar_artifact.inc"
    ;
const char* const kFlatPlateJson =
#include "flat_plate_artifact.inc"
    ;

ArtifactMpe ParseMpe(const JsonFields& f, const Json& root) {
  if (!f.Has(root, "mpe")) return {};
  return ParseCheckLimits(f, root["mpe"], "mpe");
}

void ParseSphereBar(const JsonFields& f, const Json& root, CheckArtifact& a) {
  CheckKnownKeys(f, root, "(top level)",
                 {"format", "version", "type", "name", "comment", "sphere_diameters_mm", "center_distance_mm", "mpe"});
  a.sphere_diameters_mm = f.Numbers(f.Get(root, "sphere_diameters_mm", ""), "sphere_diameters_mm", 2);
  for (double d : a.sphere_diameters_mm)
    if (!(d >= 1 && d <= 200)) f.Fail("sphere_diameters_mm", "two diameters from 1 to 200 mm");
  a.center_distance_mm = f.NumberIn(f.Get(root, "center_distance_mm", ""), "center_distance_mm", 1, 2000);
  if (a.center_distance_mm < 0.5 * (a.sphere_diameters_mm[0] + a.sphere_diameters_mm[1]))
    f.Fail("center_distance_mm", "at least the sum of the two radii (the spheres cannot overlap)");
}

void ParseFlatPlate(const JsonFields& f, const Json& root, CheckArtifact& a) {
  CheckKnownKeys(f, root, "(top level)",
                 {"format", "version", "type", "name", "comment", "length_mm", "width_mm", "flatness_mm", "mpe"});
  a.length_mm = f.NumberIn(f.Get(root, "length_mm", ""), "length_mm", 5, 2000);
  a.width_mm = f.NumberIn(f.Get(root, "width_mm", ""), "width_mm", 5, 2000);
  a.flatness_mm = f.NumberIn(f.Get(root, "flatness_mm", ""), "flatness_mm", 0, 10);
}

std::optional<double> OptionalLimit(const JsonFields& f, const Json& block, const std::string& path, const char* key) {
  if (!f.Has(block, key)) return std::nullopt;
  return f.NumberIn(block[key], JsonFields::Join(path, key), 1e-6, 100);
}

}  // namespace

ArtifactMpe ParseCheckLimits(const JsonFields& f, const Json& block, const std::string& path) {
  CheckKnownKeys(f, block, path, {"probing_form_mm", "probing_size_mm", "sphere_spacing_mm", "flatness_mm", "comment"});
  ArtifactMpe limits;
  limits.probing_form_mm = OptionalLimit(f, block, path, "probing_form_mm");
  limits.probing_size_mm = OptionalLimit(f, block, path, "probing_size_mm");
  limits.sphere_spacing_mm = OptionalLimit(f, block, path, "sphere_spacing_mm");
  limits.flatness_mm = OptionalLimit(f, block, path, "flatness_mm");
  return limits;
}

CheckArtifact ParseCheckArtifact(const std::string& json_text, const std::string& source_name) {
  const JsonFields f(source_name);
  const Json root = f.Parse(json_text);
  if (f.String(f.Get(root, "format", ""), "format") != "colorscan-artifact") f.Fail("format", "\"colorscan-artifact\"");
  const int version = f.Integer(f.Get(root, "version", ""), "version", 0, 1000000);
  if (version > 1) f.Fail("version", "1 (this file is version " + std::to_string(version) + ", from a newer colorscan)");
  if (version < 1) f.Fail("version", "1");
  CheckArtifact a;
  const std::string type = f.String(f.Get(root, "type", ""), "type");
  if (type == "sphere-bar") {
    a.type = CheckArtifact::Type::kSphereBar;
    ParseSphereBar(f, root, a);
  } else if (type == "flat-plate") {
    a.type = CheckArtifact::Type::kFlatPlate;
    ParseFlatPlate(f, root, a);
  } else {
    f.Fail("type", "\"sphere-bar\" or \"flat-plate\"");
  }
  a.name = f.Has(root, "name") ? f.String(root["name"], "name") : type;
  a.mpe = ParseMpe(f, root);
  return a;
}

bool IsBuiltinCheckArtifact(const std::string& name) { return name == "sphere-bar" || name == "flat-plate"; }

CheckArtifact CheckArtifactByName(const std::string& spec) {
  if (spec == "sphere-bar") return ParseCheckArtifact(kSphereBarJson, "resources/artifacts/sphere-bar.json");
  if (spec == "flat-plate") return ParseCheckArtifact(kFlatPlateJson, "resources/artifacts/flat-plate.json");
  if (!std::filesystem::exists(spec))
    throw InputError("--artifact " + spec + ": not a known artifact (sphere-bar, flat-plate) and no such file");
  return ParseCheckArtifact(ReadWholeFile(spec), spec);
}

}  // namespace colorscan::core
