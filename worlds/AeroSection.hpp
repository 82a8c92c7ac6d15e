#pragma once
// The `wind:` and `drag:` sections of a scenario (schema in worlds/README.md).
#include "engine/AeroParams.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {

/// Reads `wind` and `drag` from the scenario root into `aero`; throws ScenarioError.
void readAeroSections(YamlSection& root, AeroParams& aero);

}  // namespace slungsim
