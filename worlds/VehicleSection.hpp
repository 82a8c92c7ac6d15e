#pragma once
// The `vehicle:` (with the rotor layout) and `ground:` sections of a scenario (schema in
// worlds/README.md), and the ground-clearance check of the initial state.
#include "engine/Simulation.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {

/// Reads `vehicle` from the scenario root; throws ScenarioError.
void readVehicleSection(YamlSection& root, VehicleParams& vehicle);
/// Reads `vehicle.rotors` (the layout, or its arms, and the rotor constants).
void readRotors(YamlSection& vehicle, RotorParams& rotors);
/// Reads the list `key` of `vehicle.rotors` (instead of the layout), if present.
void readRotorArms(YamlSection& rotors, RotorParams& p, const std::string& key);
/// Reads the list `key` of `vehicle` (its rotor faults), if present; two faults of one rotor at
/// the same time are an error at the second's `at_s`.
void readRotorFaults(YamlSection& vehicle, VehicleParams& v, const std::string& key);
/// With the ground enabled, neither the vehicle's nor the load's contact sphere may start below
/// it (resting on it is allowed); throws ScenarioError at initial.position_m or ground.height_m.
void checkGroundClearance(YamlSection& root, const SimulationSetup& setup);

}  // namespace slungsim
