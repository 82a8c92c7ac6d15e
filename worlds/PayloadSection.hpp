#pragma once
// The `payload:` section of a scenario (schema in worlds/README.md): the kind (rod, chain,
// cable) and its keys, and the elastic cable's check against the physics step.
#include "engine/Simulation.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {

/// Reads `payload` from the scenario root; throws ScenarioError at the offending key.
void readPayloadSection(YamlSection& root, PayloadParams& payload);
/// Reads the chain's `key` (links: a count over length_m, or a list of links).
void readChain(YamlSection& payload, PayloadParams& p, const std::string& key);
/// Reads `payload.elastic` into the cable.
void readElastic(YamlSection& payload, CableParams& cable);
/// An elastic cable is integrated explicitly: its axial mode must be resolved by the physics
/// step (omega dt <= 1); throws ScenarioError at payload.elastic.stiffness_EA_N.
void checkCableStiffness(YamlSection& root, const SimulationSetup& setup);

}  // namespace slungsim
