#pragma once
// Controllers are registered by name so a scenario and the CLI can pick one. Each entry declares
// its gains (name, default, meaning) and named presets; the scenario loader validates gain keys
// against this table, so adding a controller is adding one file and one registration line.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/Controller.hpp"
#include "controllers/NumberRule.hpp"

namespace slungsim {

struct GainSpec {
  std::string name;         ///< key under `controller.gains`, with its unit suffix
  double default_value;     ///< value used when the scenario does not set it
  std::string description;  ///< one line, shown by `slungsim list`
  /// The values it may take, checked by the loader at the gain's key and by resolveGains() for
  /// presets and code.
  NumberRule domain = NumberRule::any();
};

using GainValues = std::map<std::string, double>;

struct ControllerEntry {
  std::string name;
  std::string description;
  std::vector<GainSpec> gains;
  std::map<std::string, GainValues> presets;  ///< preset name -> gains overriding the defaults
  std::function<std::unique_ptr<Controller>(const PlantModel&, const GainValues&)> make;
  /// What the law assumes of the payload when it is not the paper's rod (a chain, a cable);
  /// empty when it only reads alpha/beta, the direction at the attachment, and so flies any kind.
  std::string payload_model_note;

  /// Defaults, then the preset (if any), then explicit values. Throws std::invalid_argument
  /// naming an unknown gain or preset, or a value outside its gain's domain.
  GainValues resolveGains(const std::string& preset, const GainValues& explicit_values) const;
  /// The gain called `name`, or nullptr.
  const GainSpec* gain(const std::string& name) const;
  /// Narrows the domain of the named gains (registration helper).
  void restrict(const std::vector<std::string>& names, const NumberRule& domain);
};

class ControllerRegistry {
 public:
  /// The registry with every built-in controller.
  static const ControllerRegistry& builtIn();

  void add(ControllerEntry entry);
  const ControllerEntry* find(const std::string& name) const;
  const std::vector<ControllerEntry>& entries() const { return entries_; }
  /// Throws std::invalid_argument listing the known names if `name` is unknown.
  std::unique_ptr<Controller> make(const std::string& name, const std::string& preset,
                                   const GainValues& gains, const PlantModel& plant) const;

 private:
  std::vector<ControllerEntry> entries_;
};

/// Registration functions, one per controller file, called by ControllerRegistry::builtIn().
void registerSlidingModeController(ControllerRegistry& registry);
void registerConstantController(ControllerRegistry& registry);
void registerComparisonController(ControllerRegistry& registry);
void registerPidCascadeController(ControllerRegistry& registry);
void registerLqrController(ControllerRegistry& registry);

}  // namespace slungsim
