#include "controllers/TeamControllerRegistry.hpp"

#include <algorithm>
#include <stdexcept>

#include "controllers/DecentralizedTeam.hpp"

namespace slungsim {

GainValues TeamControllerEntry::resolveGains(const std::string& preset,
                                             const GainValues& explicit_values) const {
  // One implementation of the rules and messages: ControllerEntry's.
  ControllerEntry table;
  table.name = name;
  table.gains = gains;
  table.presets = presets;
  return table.resolveGains(preset, explicit_values);
}

const GainSpec* TeamControllerEntry::gain(const std::string& gain_name) const {
  auto it = std::find_if(gains.begin(), gains.end(),
                         [&](const GainSpec& g) { return g.name == gain_name; });
  return it == gains.end() ? nullptr : &*it;
}

void TeamControllerRegistry::add(TeamControllerEntry entry) {
  if (find(entry.name) != nullptr) {
    throw std::invalid_argument("team controller '" + entry.name + "' registered twice");
  }
  entries_.push_back(std::move(entry));
}

const TeamControllerEntry* TeamControllerRegistry::find(const std::string& name) const {
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const TeamControllerEntry& entry) { return entry.name == name; });
  return it == entries_.end() ? nullptr : &*it;
}

std::unique_ptr<TeamController> TeamControllerRegistry::make(const std::string& name,
                                                             const std::string& preset,
                                                             const GainValues& gains,
                                                             const TeamPlantModel& plant) const {
  const TeamControllerEntry* entry = find(name);
  if (entry == nullptr) {
    std::string known;
    for (const TeamControllerEntry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
    throw std::invalid_argument("unknown team controller '" + name +
                                "'; known team controllers: " + known);
  }
  checkTeamPlant(plant);
  return entry->make(plant, entry->resolveGains(preset, gains));
}

void registerDecentralizedTeams(TeamControllerRegistry& registry, const ControllerRegistry& laws) {
  for (const ControllerEntry& law : laws.entries()) {
    TeamControllerEntry entry;
    entry.name = std::string(kDecentralizedPrefix) + law.name;
    entry.description = "every vehicle flies '" + law.name +
                        "' on the payload reference plus its formation offset: " + law.description;
    entry.gains = law.gains;
    entry.presets = law.presets;
    // The law's entry is copied: the team keeps no pointer into `laws`.
    entry.make = [law](const TeamPlantModel& plant,
                       const GainValues& values) -> std::unique_ptr<TeamController> {
      std::vector<std::unique_ptr<Controller>> per_vehicle;
      for (const PlantModel& vehicle : plant.vehicles)
        per_vehicle.push_back(law.make(vehicle, values));
      return std::make_unique<DecentralizedTeam>(plant, std::move(per_vehicle));
    };
    registry.add(std::move(entry));
  }
}

const TeamControllerRegistry& TeamControllerRegistry::builtIn() {
  static const TeamControllerRegistry registry = [] {
    TeamControllerRegistry r;
    registerCooperativeGeometricTeam(r);
    registerDecentralizedTeams(r, ControllerRegistry::builtIn());
    return r;
  }();
  return registry;
}

}  // namespace slungsim
