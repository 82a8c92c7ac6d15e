#pragma once
// What the scenario loader says about a bad YAML text: the message of its ScenarioError, or
// "no error". Shared by the loader's section tests.
#include <string>
#include <vector>

#include "worlds/ScenarioLoader.hpp"

namespace slungsim::testing {

/// The loader's error for `yaml` (read as file "test.yaml", with --set overrides `sets`).
inline std::string errorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    ScenarioLoader::loadString(yaml, "test.yaml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace slungsim::testing
