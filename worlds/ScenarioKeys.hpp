#pragma once
// The scenario's key tables, one per YAML section (worlds/KeyTable.hpp says what a row holds).
// Internal to worlds/: the section readers read through them, ScenarioSchema lists and writes
// them. Adding a key is adding a row to its table (and its field in the Params struct, whose
// default is the key's default). The tables are in worlds/ScenarioRunKeys.cpp (top level, rates,
// reference, input_noise, limits, sensors, ground), ScenarioVehicleKeys.cpp (vehicle, initial,
// controller), ScenarioPayloadKeys.cpp and ScenarioAeroKeys.cpp (wind, drag); ScenarioKeys.cpp
// holds the sections.

#include "engine/AeroParams.hpp"
#include "engine/SensorModel.hpp"
#include "worlds/KeyTable.hpp"
#include "worlds/Scenario.hpp"

namespace slungsim {

// Limits on the work one run may ask for (documented in worlds/README.md).
inline constexpr double kMaxDuration_s = 1e7;
inline constexpr double kMaxPhysicsRate_hz = 1e6;
inline constexpr double kMaxTicks = 1e9;
inline constexpr int kMaxSawtoothCycles = 1000000;
/// Air speeds beyond this are not a wind this model describes (and overflow the turbulence axes).
inline constexpr double kMaxWind_m_s = 1000.0;

/// The count form of a chain (`links: N` over `length_m`), the loader's own struct: N equal links.
struct UniformChain {
  int links = 5;
  double length_m = 1.0;
  double line_mass_kg = 0.0;  ///< the whole line's, spread along the links
  double link_mass_kg = 0.0;  ///< a point mass at each link's lower end
};

const KeyTable<Scenario>& scenarioTextKeys();        // name, description
const KeyTable<SimulationParams>& simulationKeys();  // duration_s, gravity_m_s2, seed
const KeyTable<RateParams>& rateKeys();              // rates
const KeyTable<VehicleParams>& vehicleKeys();        // vehicle
const KeyTable<RotorParams>& rotorKeys();            // vehicle.rotors
const KeyTable<RotorArm>& armKeys();                 // vehicle.rotors.arms[]
const KeyTable<RotorFault>& faultKeys();             // vehicle.faults[]
const KeyTable<PayloadParams>& payloadKeys();        // payload (kind, shared and rod keys)
const KeyTable<PayloadParams>& alphaLimitKeys();     // payload.alpha_limit
const KeyTable<UniformChain>& uniformChainKeys();    // payload, kind chain, count form
const KeyTable<ChainLink>& chainLinkKeys();          // payload.links[]
const KeyTable<CableParams>& cableKeys();            // payload, kind cable
const KeyTable<CableParams>& elasticKeys();          // payload.elastic
const KeyTable<InitialState>& initialKeys();         // initial
const KeyTable<ControllerChoice>& controllerKeys();  // controller
const KeyTable<ReferenceSpec>& referenceKeys();      // reference
const KeyTable<Waypoint>& waypointKeys();            // reference.waypoints[]
const KeyTable<InputNoiseParams>& inputNoiseKeys();  // input_noise
const KeyTable<DivergenceLimits>& limitKeys();       // limits
const KeyTable<SensorParams>& sensorKeys();          // sensors
const KeyTable<WindParams>& windKeys();              // wind
const KeyTable<MeanWindParams>& meanWindKeys();      // wind.mean
const KeyTable<GustParams>& gustKeys();              // wind.gusts[]
const KeyTable<DrydenParams>& turbulenceKeys();      // wind.turbulence
const KeyTable<ShearParams>& shearKeys();            // wind.shear
const KeyTable<DragParams>& dragKeys();              // drag
const KeyTable<GroundParams>& groundKeys();          // ground

/// The list form of the vehicles (`vehicles: [{<vehicle keys>, initial: ..., controller: ...}]`).
inline const std::string kVehiclesKey = "vehicles";
/// The scenario gives its vehicles as the `vehicles:` list (not `vehicle:` with top-level
/// `initial:` and `controller:`).
inline bool vehiclesAsList(const YamlSection& root) {
  return root.has(kVehiclesKey);
}
/// The mapping that holds vehicle 0's `initial:` and `controller:`: the root, or the list's
/// first element (for the checks that name a key of them).
YamlSection vehicleScope(YamlSection& root);
/// The `vehicles` row of `slungsim schema`.
KeyInfo vehiclesListInfo();

/// One top-level section of the scenario (or the top level itself): how the loader reads it, how
/// scenario.yaml writes it, and its rows for `slungsim schema`. The loader, the writer and the
/// schema walk the one list scenarioSections() returns, in document order.
struct ScenarioSection {
  std::string name;  ///< "payload"; "" for the top-level keys
  std::function<void(YamlSection& root, Scenario& scenario)> read;
  std::function<void(YAML::Node root, const Scenario& scenario)> write;
  std::function<std::vector<KeyInfo>()> keys;
};
const std::vector<ScenarioSection>& scenarioSections();

}  // namespace slungsim
