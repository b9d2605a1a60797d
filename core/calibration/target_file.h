#pragma once
// The parts every target JSON shares (resources/targets/*.json): "format": "colorscan-target",
// "version": 1, and a Validate() problem ("field: what is expected") turned into an error
// naming the file and the field. Include only from .cc files: it pulls in nlohmann/json.

#include <string>

#include "core/io/json_fields.h"

namespace colorscan::core {

// Parses the text and checks format and version; returns the root object.
Json ParseTargetFile(const JsonFields& f, const std::string& json_text);
// Throws when `problem` (from a target's Validate()) is not empty.
void FailOnProblem(const JsonFields& f, const std::string& problem);

}  // namespace colorscan::core
