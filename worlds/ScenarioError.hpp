#pragma once
#include <stdexcept>
#include <string>

namespace slungsim {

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
