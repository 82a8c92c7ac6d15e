// The scenario's sections (scenarioSections()); the key tables are in Scenario*Keys.cpp.
#include "worlds/ScenarioKeys.hpp"

#include <filesystem>

#include "controllers/ControllerRegistry.hpp"
#include "engine/SlungPayload.hpp"
#include "worlds/AeroSection.hpp"
#include "worlds/PayloadSection.hpp"
#include "worlds/VehicleSection.hpp"

namespace slungsim {

YamlSection vehicleScope(YamlSection& root) {
  if (!vehiclesAsList(root)) return root;
  return root.sections(kVehiclesKey).front();
}

KeyInfo vehiclesListInfo() {
  KeyInfo info;
  info.path = kVehiclesKey;
  info.type = KeyType::List;
  info.default_text = "[]";
  info.domain = "a list of one mapping (several vehicles are not built yet)";
  info.doc =
      "instead of `vehicle`, `initial` and `controller`: the vehicles as a list, each "
      "element holding the vehicle keys plus its own `initial` and `controller`";
  return info;
}

std::string sectionName(const std::string& table_path) {
  std::string name = table_path.substr(table_path.rfind('.') + 1);
  if (name.size() > 2 && name.ends_with("[]")) name.resize(name.size() - 2);
  return name;
}

namespace {

template <class S>
std::vector<KeyInfo> listed(const KeyTable<S>& table, const S& defaults = S{}) {
  std::vector<KeyInfo> out;
  for (const KeyInfo& info : keyInfos(table, defaults)) {
    const bool container = info.type == KeyType::Mapping || info.type == KeyType::List;
    if (container && (info.doc.empty() || info.path.ends_with(".gains"))) continue;
    out.push_back(info);
  }
  return out;
}

template <class... Lists>
std::vector<KeyInfo> joined(Lists... lists) {
  std::vector<KeyInfo> out;
  (out.insert(out.end(), lists.begin(), lists.end()), ...);
  return out;
}

/// A section whose keys are one table over one part of the scenario.
template <class S>
ScenarioSection plainSection(const KeyTable<S>& (*table)(), S& (*part)(Scenario&)) {
  return {table().path,
          [table, part](YamlSection& root, Scenario& sc) { readSection(root, part(sc), table()); },
          [table, part](YAML::Node root, const Scenario& sc) {
            YAML::Node n(YAML::NodeType::Map);
            writeKeys(n, part(const_cast<Scenario&>(sc)), table());
            root[table().path] = n;
          },
          [table] { return listed(table()); }};
}

void readController(YamlSection& root, Scenario& sc) {
  ControllerChoice& c = sc.controller;
  YamlSection s = readSection(root, c, controllerKeys());
  try {
    (void)ControllerRegistry::builtIn().find(c.name)->resolveGains(c.preset, c.gains);
  } catch (const std::invalid_argument& e) {
    s.fail("", e.what());
  }
}

/// The jitter's bound is the control period (rates.control_hz), known once the rates are read.
void readSensors(YamlSection& root, Scenario& sc) {
  KeyTable<SensorParams> table = sensorKeys();
  for (Key<SensorParams>& k : table.keys) {
    if (k.name == nameOf(table, &SensorParams::jitter_max_ticks)) {
      k.rule.hi = sc.setup.sim.rates.control_period_ticks - 1;
    }
  }
  readSection(root, sc.setup.sensors, table);
}

/// The `vehicles:` list: each element holds the vehicle keys plus its own `initial:` and
/// `controller:`. One element is the same vehicle as `vehicle:` with top-level `initial:` and
/// `controller:`; the two forms do not mix.
void readVehicles(YamlSection& root, Scenario& sc) {
  VehicleSetup& v = sc.setup.vehicles[0];
  if (!vehiclesAsList(root)) {
    readVehicleSection(root, v.params);
    return;
  }
  const std::string& list = kVehiclesKey;
  for (const std::string& single :
       {vehicleKeys().path, initialKeys().path, controllerKeys().path}) {
    if (root.has(single)) {
      root.fail(list, "give either '" + list + "' (each element with its own '" +
                          initialKeys().path + "' and '" + controllerKeys().path + "') or '" +
                          vehicleKeys().path + "' with top-level '" + initialKeys().path +
                          "' and '" + controllerKeys().path + "', not both (found '" + single +
                          "' too)");
    }
  }
  std::vector<YamlSection> elements = root.sections(list);
  if (elements.size() > 1) {
    root.fail(list,
              "several vehicles need a payload that several lines can carry (not built "
              "yet); give one element, got " +
                  std::to_string(elements.size()));
  }
  if (elements.empty()) root.fail(list, "expected a list of one vehicle, got an empty list");
  YamlSection& e = elements[0];
  readKeys(e, v.params, vehicleKeys());
  readSection(e, v.initial, initialKeys());
  readController(e, sc);
  e.finish();
}

template <class S>
void writeSection(YAML::Node root, const S& part, const KeyTable<S>& table,
                  const std::string& kind = "") {
  YAML::Node n(YAML::NodeType::Map);
  writeKeys(n, part, table, kind);
  root[sectionName(table.path)] = n;
}

}  // namespace

const std::vector<ScenarioSection>& scenarioSections() {
  static const std::vector<ScenarioSection> sections = {
      {"",
       [](YamlSection& root, Scenario& sc) {
         readKeys(root, sc, scenarioTextKeys());
         readKeys(root, sc.setup.sim, simulationKeys());
       },
       [](YAML::Node root, const Scenario& sc) {
         writeKeys(root, sc, scenarioTextKeys());
         writeKeys(root, sc.setup.sim, simulationKeys());
       },
       [] { return joined(listed(scenarioTextKeys()), listed(simulationKeys())); }},
      plainSection<RateParams>(rateKeys,
                               [](Scenario& sc) -> RateParams& { return sc.setup.sim.rates; }),
      {"vehicle", readVehicles,
       [](YAML::Node root, const Scenario& sc) {  // the one-vehicle form
         writeSection(root, sc.setup.vehicles[0].params, vehicleKeys());
       },
       [] {
         return joined(listed(vehicleKeys()), listed(rotorKeys()), listed(armKeys()),
                       listed(faultKeys()), std::vector<KeyInfo>{vehiclesListInfo()});
       }},
      {"payload",
       [](YamlSection& root, Scenario& sc) { readPayloadSection(root, sc.setup.payload); },
       [](YAML::Node root, const Scenario& sc) {
         const PayloadParams& p = sc.setup.payload;
         const std::string kind = payloadKindName(p.kind);
         YAML::Node n(YAML::NodeType::Map);
         writeKeys(n, p, payloadKeys(), kind);
         writeKeys(n, p.cable, cableKeys(), kind);
         root[payloadKeys().path] = n;
       },
       [] {
         return joined(listed(payloadKeys()), listed(alphaLimitKeys()), listed(uniformChainKeys()),
                       listed(chainLinkKeys()), listed(cableKeys()), listed(elasticKeys()));
       }},
      {"initial",
       [](YamlSection& root, Scenario& sc) {
         if (!vehiclesAsList(root)) readSection(root, sc.setup.vehicles[0].initial, initialKeys());
       },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.setup.vehicles[0].initial, initialKeys());
       },
       [] { return listed(initialKeys()); }},
      {"controller",
       [](YamlSection& root, Scenario& sc) {
         if (!vehiclesAsList(root)) readController(root, sc);
       },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.controller, controllerKeys());
       },
       [] { return listed(controllerKeys()); }},
      {"reference",
       [](YamlSection& root, Scenario& sc) { readSection(root, sc.reference, referenceKeys()); },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.reference, referenceKeys());
       },
       [] { return joined(listed(referenceKeys()), listed(waypointKeys())); }},
      plainSection<InputNoiseParams>(
          inputNoiseKeys,
          [](Scenario& sc) -> InputNoiseParams& { return sc.setup.sim.input_noise; }),
      plainSection<DivergenceLimits>(
          limitKeys, [](Scenario& sc) -> DivergenceLimits& { return sc.setup.sim.limits; }),
      {"sensors", readSensors,
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.setup.sensors, sensorKeys());
       },
       [] { return listed(sensorKeys()); }},
      {"wind", [](YamlSection& root, Scenario& sc) { readAeroSections(root, sc.setup.aero); },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.setup.aero.wind, windKeys());
         writeSection(root, sc.setup.aero.drag, dragKeys());
       },
       [] {
         return joined(listed(meanWindKeys()), listed(windKeys()), listed(gustKeys()),
                       listed(turbulenceKeys()), listed(shearKeys()), listed(dragKeys()));
       }},
      plainSection<GroundParams>(groundKeys,
                                 [](Scenario& sc) -> GroundParams& { return sc.setup.sim.ground; }),
  };
  return sections;
}

}  // namespace slungsim
