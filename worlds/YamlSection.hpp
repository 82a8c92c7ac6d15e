#pragma once
// A typed, position-aware view of one YAML mapping. Every read names its full key path; every
// error names file:line:col (or the --set override that produced the value); finish() rejects
// keys that were never read, so a typo is an error, not a silently ignored setting.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "worlds/ScenarioError.hpp"

namespace slungsim {

/// A check on a number, with the words used in the error ("a number > 0").
struct NumberRule {
  std::function<bool(double)> accepts;
  std::string expectation;
  static NumberRule any() {
    return {[](double) { return true; }, "a number"};
  }
  static NumberRule positive() {
    return {[](double v) { return v > 0; }, "a number > 0"};
  }
  static NumberRule nonNegative() {
    return {[](double v) { return v >= 0; }, "a number >= 0"};
  }
  static NumberRule between(double lo, double hi);
};

struct YamlDocument {
  std::string file;                              ///< for messages
  std::map<std::string, std::string> overrides;  ///< key path -> "--set k=v" text
};

class YamlSection {
 public:
  YamlSection(YAML::Node node, std::string path, std::shared_ptr<const YamlDocument> doc);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback,
                const NumberRule& rule = NumberRule::any());
  int integer(const std::string& key, int fallback, int min_value);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed = {});
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback);
  /// A nested mapping (an empty section if the key is absent).
  YamlSection section(const std::string& key);
  /// A sequence of mappings.
  std::vector<YamlSection> sections(const std::string& key);
  /// All (key, number) pairs of a nested mapping, e.g. controller gains.
  std::map<std::string, double> numberMap(const std::string& key);
  /// Throws for every key present but never read.
  void finish() const;
  /// Keys present in this mapping, in file order.
  std::vector<std::string> keys() const;
  /// True if the value at `key` (or a mapping above it) came from a --set override.
  bool overridden(const std::string& key) const;
  /// Marks a key as read without reading it (it is deliberately ignored).
  void ignore(const std::string& key) { used_.insert(key); }

  /// Error at `key` (or at this section itself when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string keyPath(const std::string& key) const;

 private:
  YAML::Node child(const std::string& key) const;
  std::string location(const YAML::Node& node, const std::string& key_path) const;
  static std::string describe(const YAML::Node& node);

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlDocument> doc_;
  mutable std::set<std::string> used_;
};

}  // namespace slungsim
