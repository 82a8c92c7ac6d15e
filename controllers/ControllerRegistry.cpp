#include "controllers/ControllerRegistry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace slungsim {

const GainSpec* ControllerEntry::gain(const std::string& gain_name) const {
  auto it = std::find_if(gains.begin(), gains.end(),
                         [&](const GainSpec& g) { return g.name == gain_name; });
  return it == gains.end() ? nullptr : &*it;
}

void ControllerEntry::restrict(const std::vector<std::string>& names, const NumberRule& domain) {
  for (const std::string& n : names) {
    auto it =
        std::find_if(gains.begin(), gains.end(), [&](const GainSpec& g) { return g.name == n; });
    if (it == gains.end()) throw std::invalid_argument("controller '" + name + "': no gain " + n);
    it->domain = domain;
  }
}

GainValues ControllerEntry::resolveGains(const std::string& preset,
                                         const GainValues& explicit_values) const {
  GainValues values;
  for (const GainSpec& spec : gains) {
    values[spec.name] = spec.default_value;
  }
  auto apply = [&](const GainValues& overrides, const std::string& origin) {
    for (const auto& [key, value] : overrides) {
      if (!values.contains(key)) {
        std::string known;
        for (const GainSpec& spec : gains) {
          known += (known.empty() ? "" : ", ") + spec.name;
        }
        throw std::invalid_argument("controller '" + name + "' has no gain '" + key + "' (" +
                                    origin + "); known gains: " + known);
      }
      const GainSpec* spec = gain(key);
      if (!spec->domain.accepts(value)) {
        throw std::invalid_argument("controller '" + name + "' gain '" + key + "' (" + origin +
                                    "): expected " + spec->domain.expectation() + ", got " +
                                    numberText(value));
      }
      values[key] = value;
    }
  };
  if (!preset.empty()) {
    auto it = presets.find(preset);
    if (it == presets.end()) {
      std::string known;
      for (const auto& [preset_name, unused] : presets) {
        known += (known.empty() ? "" : ", ") + preset_name;
      }
      throw std::invalid_argument("controller '" + name + "' has no preset '" + preset +
                                  "'; known presets: " + (known.empty() ? "(none)" : known));
    }
    apply(it->second, "preset " + preset);
  }
  apply(explicit_values, "scenario");
  return values;
}

void ControllerRegistry::add(ControllerEntry entry) {
  if (find(entry.name) != nullptr) {
    throw std::invalid_argument("controller '" + entry.name + "' registered twice");
  }
  entries_.push_back(std::move(entry));
}

const ControllerEntry* ControllerRegistry::find(const std::string& name) const {
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const ControllerEntry& entry) { return entry.name == name; });
  return it == entries_.end() ? nullptr : &*it;
}

std::unique_ptr<Controller> ControllerRegistry::make(const std::string& name,
                                                     const std::string& preset,
                                                     const GainValues& gains,
                                                     const PlantModel& plant) const {
  const ControllerEntry* entry = find(name);
  if (entry == nullptr) {
    std::string known;
    for (const ControllerEntry& e : entries_) {
      known += (known.empty() ? "" : ", ") + e.name;
    }
    throw std::invalid_argument("unknown controller '" + name + "'; known controllers: " + known);
  }
  return entry->make(plant, entry->resolveGains(preset, gains));
}

const ControllerRegistry& ControllerRegistry::builtIn() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r;
    registerSlidingModeController(r);
    registerConstantController(r);
    registerComparisonController(r);
    registerPidCascadeController(r);
    registerLqrController(r);
    // Further controllers register here (one line each).
    return r;
  }();
  return registry;
}

}  // namespace slungsim
