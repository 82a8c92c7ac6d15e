#pragma once
// Loads a scenario YAML file (schema: worlds/README.md) into validated plain structs.
// `overrides` are "key.path=value" strings (the CLI's --set), applied to the document before
// validation and validated exactly like the file; errors name the override instead of a line.

#include <string>
#include <vector>

#include "worlds/Scenario.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {

class ScenarioLoader {
 public:
  /// Throws ScenarioError (bad content, with location and key) for any invalid input, including
  /// a missing file and YAML syntax errors.
  static Scenario loadFile(const std::string& path, const std::vector<std::string>& overrides = {});
  static Scenario loadString(const std::string& yaml, const std::string& name_for_messages,
                             const std::vector<std::string>& overrides = {});
  /// Where the shipped worlds are: $SLUNGSIM_WORLDS_DIR if set (an installed Python package
  /// sets it to its copy), else this source tree's worlds/.
  static std::string worldsDirectory();
  /// The shipped worlds (worlds/*.yaml), sorted by file name.
  static std::vector<std::string> shippedWorlds();
  /// Resolves a scenario argument: a path, or the name of a shipped world ("hover").
  static std::string resolve(const std::string& scenario_argument);
};

}  // namespace slungsim
