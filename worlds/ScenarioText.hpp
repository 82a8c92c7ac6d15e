#pragma once
// From text to a YAML tree, strictly: a scenario is valid UTF-8 holding exactly one YAML document
// whose top level is a mapping; a byte-order mark is accepted only as the file's first character.
// --set overrides ("a.b.c=value") are applied to that tree before validation. The file and every
// value go through worlds/YamlText.hpp (libfyaml first, limits; yaml-cpp builds the tree).

#include <yaml-cpp/yaml.h>

#include <string>

#include "worlds/YamlSection.hpp"

namespace slungsim {

/// Parses a scenario file's text. Throws ScenarioError with file:line:col for bad bytes, a BOM
/// after the start, YAML syntax errors, tags, input over the limits of YamlText, a second
/// document and a top level that is not a mapping.
YAML::Node parseScenarioText(const std::string& yaml, const std::string& file);

/// Applies one "a.b.c=value" override to `root`; `value` is parsed as YAML (numbers, bools,
/// lists). An empty or null value is an error (it would otherwise reset the key to its default).
void applyOverride(YAML::Node& root, const std::string& assignment, YamlDocument& doc);

}  // namespace slungsim
