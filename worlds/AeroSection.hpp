#pragma once
// The `wind:` and `drag:` sections of a scenario (keys in worlds/ScenarioAeroKeys.cpp).

#include "engine/AeroParams.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {

/// Reads `wind` and `drag` from the scenario root into `aero`; throws ScenarioError.
void readAeroSections(YamlSection& root, AeroParams& aero);
/// The parts of `wind` (its table's nested keys read through these).
void readMeanWind(YamlSection& wind, WindParams& w);
void readGusts(YamlSection& wind, WindParams& w, const std::string& key);
void readTurbulence(YamlSection& wind, WindParams& w);
void readShear(YamlSection& wind, WindParams& w);

}  // namespace slungsim
