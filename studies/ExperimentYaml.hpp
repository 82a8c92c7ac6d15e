#pragma once
// Internal to studies/: the strict YAML reads of the experiment loader (studies/Experiment.cpp).
// Every failure throws ScenarioError at the node's position ("file:line:col: key '...': ...").

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace slungsim::experiment_yaml {

/// Positioned errors for one experiment file.
class Where {
 public:
  explicit Where(std::string file) : file_(std::move(file)) {}
  std::string at(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// "nothing", "null", the quoted scalar, "a list" or "a mapping" (for messages).
std::string describe(const YAML::Node& n);

/// The --set text of a value node: scalars as written, lists and mappings in flow style.
std::string valueText(const YAML::Node& n);

/// The (key node, value node) pairs of a mapping, rejecting duplicate keys.
std::vector<std::pair<YAML::Node, YAML::Node>> entries(const YAML::Node& map, const Where& where,
                                                       const std::string& path);

/// A whole number in [0, max_value], written as decimal digits.
std::uint64_t parseUnsigned(const YAML::Node& n, const Where& where, const std::string& key,
                            std::uint64_t max_value);

/// A finite number.
double parseNumber(const YAML::Node& n, const Where& where, const std::string& key);

/// A key path like payload.mass_kg (letters, digits, '_' and inner single dots).
void checkKeyPath(const YAML::Node& n, const Where& where, const std::string& context);

/// A non-empty list of non-null values, each as its --set text.
std::vector<std::string> valueList(const YAML::Node& n, const Where& where, const std::string& key);

/// A grid list that names one value twice would make identical runs: the error names both.
void rejectRepeatedValues(const YAML::Node& list, const Where& where, const std::string& key);

/// Zipped lists advance together: two positions with the same values in every list of the
/// group would make identical runs.
void rejectRepeatedZipEntries(const std::vector<YAML::Node>& lists, const Where& where,
                              const std::string& key);

}  // namespace slungsim::experiment_yaml
