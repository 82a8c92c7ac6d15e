#pragma once
// Team laws registered by name, as ControllerRegistry does for single-vehicle laws: each entry
// declares its gains (GainSpec: name with unit, default, domain, doc) and presets, and makes the
// law from resolved gains and a TeamPlantModel. Built in:
//   "cooperative-geometric"     CooperativeGeometricTeam (its own gain table);
//   "decentralized:<law>"       DecentralizedTeam flying <law> (any entry of
//                               ControllerRegistry::builtIn(), with that law's gains and presets)
//                               on every vehicle, each with its own PlantModel.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/TeamController.hpp"

namespace slungsim {

inline constexpr std::string_view kDecentralizedPrefix = "decentralized:";

struct TeamControllerEntry {
  std::string name;
  std::string description;
  std::vector<GainSpec> gains;
  std::map<std::string, GainValues> presets;
  std::function<std::unique_ptr<TeamController>(const TeamPlantModel&, const GainValues&)> make;

  /// Defaults, then the preset (if any), then explicit values; throws std::invalid_argument
  /// naming an unknown gain or preset or a value outside its domain (ControllerEntry's rules
  /// and messages).
  GainValues resolveGains(const std::string& preset, const GainValues& explicit_values) const;
  const GainSpec* gain(const std::string& name) const;
};

class TeamControllerRegistry {
 public:
  /// "cooperative-geometric" and "decentralized:<law>" for every built-in single-vehicle law.
  static const TeamControllerRegistry& builtIn();

  void add(TeamControllerEntry entry);
  const TeamControllerEntry* find(const std::string& name) const;
  const std::vector<TeamControllerEntry>& entries() const { return entries_; }
  /// Throws std::invalid_argument for an unknown name (listing the known ones), an unknown gain
  /// or preset, a value outside its domain, or a bad plant (checkTeamPlant).
  std::unique_ptr<TeamController> make(const std::string& name, const std::string& preset,
                                       const GainValues& gains, const TeamPlantModel& plant) const;

 private:
  std::vector<TeamControllerEntry> entries_;
};

/// Registration, one per team law.
void registerCooperativeGeometricTeam(TeamControllerRegistry& registry);
/// "decentralized:<law>" for every entry of `laws` (its gains, presets and description).
void registerDecentralizedTeams(TeamControllerRegistry& registry, const ControllerRegistry& laws);

}  // namespace slungsim
