#pragma once
// Reading an acceptance-limits block (VDI/VDE 2634 part 2's maximum permissible errors, mm):
// the rig files' "check_limits" (a rig's datasheet, docs/calibration.md "Acceptance limits")
// and an artifact file's optional "mpe". Include only from .cc files: it pulls in nlohmann/json.

#include <string>

#include "core/evaluation/artifact.h"
#include "core/io/json_fields.h"

namespace colorscan::core {

// The block's fields probing_form_mm, probing_size_mm, sphere_spacing_mm, flatness_mm, each
// optional, from 1e-6 to 100 mm; `path` names the block in errors ("check_limits", "mpe").
ArtifactMpe ParseCheckLimits(const JsonFields& f, const Json& block, const std::string& path);

}  // namespace colorscan::core
