#pragma once
// The nominal definition of a check artifact (resources/artifacts/*.json, docs/calibration.md):
// what its calibration certificate says, and the maximum permissible errors (MPE) the check's
// figures are held against. The check reads only this, never the simulator's truth.

#include <optional>
#include <string>
#include <vector>

namespace colorscan::core {

struct ArtifactMpe {  // VDI/VDE 2634 part 2's figures; unset: reported without pass/fail
  std::optional<double> probing_form_mm, probing_size_mm, sphere_spacing_mm, flatness_mm;
};

struct CheckArtifact {
  enum class Type { kSphereBar, kFlatPlate };
  Type type = Type::kSphereBar;
  std::string name;
  std::vector<double> sphere_diameters_mm;  // sphere bar: calibrated, one per sphere (2)
  double center_distance_mm = 0;            // sphere bar: calibrated distance of the centres
  double length_mm = 0, width_mm = 0;       // flat plate: size of the measured face
  double flatness_mm = 0;                   // flat plate: calibrated form deviation
  ArtifactMpe mpe;
};

// Parses an artifact JSON; throws InputError naming the source and field.
CheckArtifact ParseCheckArtifact(const std::string& json_text, const std::string& source_name);
// "sphere-bar" or "flat-plate" (compiled in from resources/artifacts/), or a JSON file.
CheckArtifact CheckArtifactByName(const std::string& spec);
bool IsBuiltinCheckArtifact(const std::string& name);

}  // namespace colorscan::core
