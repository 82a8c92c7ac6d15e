#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

namespace slungsim {

/// "file:line:col" (1-based, as editors count) of a 0-based line and column: the location every
/// positioned ScenarioError gives.
inline std::string positionText(const std::string& file, std::size_t line0, std::size_t column0) {
  return file + ":" + std::to_string(line0 + 1) + ":" + std::to_string(column0 + 1);
}

/// Bad scenario input. what() reads "file:line:col: key 'a.b': expected ..., got ...".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& location, const std::string& key, const std::string& message)
      : std::runtime_error(location + ": " + (key.empty() ? "" : "key '" + key + "': ") + message),
        location_(location),
        key_(key) {}
  const std::string& location() const { return location_; }
  const std::string& key() const { return key_; }

 private:
  std::string location_;
  std::string key_;
};

}  // namespace slungsim
