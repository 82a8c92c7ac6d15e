#pragma once
// What a State means, as data: every resolved parameter a run's continuation depends on, as
// exact "key = value" lines, and their hash. Simulation.set_state() takes a State only from a
// Simulation with the same fingerprint, and otherwise names the keys that differ.
//
// Included: the whole resolved SimulationSetup (vehicle and rotor layout, payload with every link,
// duration, gravity, rates, input noise, limits, ground, initial state, sensors, wind and drag),
// the reference, and the controller: a registered law's name and resolved gains (the State carries
// its integrators and would otherwise bring its law along), or just "python" for a Python law
// (which keeps its own state, so any Python law may continue any Python-law State).
// Left out: the seed (a State carries every random stream, so once a run has started the seed no
// longer affects it) and the names (name, description, source file, override texts: the same
// parameters written in another file are the same scenario).
//
// Doubles are written in shortest round-trip form, so equal text means equal bits.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "worlds/Scenario.hpp"

namespace slungsim::python {

struct ScenarioFingerprint {
  /// key -> value text, in one fixed order (keys as in worlds/README.md where one exists, list
  /// items indexed: "payload.chain[2].length_m", "vehicle.rotors.arms[0].angle_rad").
  std::vector<std::pair<std::string, std::string>> parameters;
  std::string hash;  ///< 16 hex digits, FNV-1a 64 of the "key = value\n" lines
};

/// `python_controller`: the run's law is a Python object, not the scenario's registered one.
ScenarioFingerprint scenarioFingerprint(const Scenario& scenario, bool python_controller);

/// The keys whose values differ, "key: A here, B in the state" joined by "; " (at most
/// `max_listed`, then "and N more"); empty when the two are equal.
std::string fingerprintDifference(const ScenarioFingerprint& here, const ScenarioFingerprint& state,
                                  std::size_t max_listed = 6);

}  // namespace slungsim::python
