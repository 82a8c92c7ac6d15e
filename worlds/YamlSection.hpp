#pragma once
// A typed, position-aware view of one YAML mapping. Every read names its full key path; every
// error names file:line:col (or the --set override that produced the value); finish() rejects
// keys that were never read, so a typo is an error, not a silently ignored setting. A key that is
// present must have a value: null (`key:`, `~`, an empty --set) is an error, never "the default";
// a key given twice is an error naming both places.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "controllers/NumberRule.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {

/// Two numbers for one message (a value beside its bound), with as many digits as it takes to
/// tell them apart: (1.5000001, 1.5) -> "1.5000001", "1.5", never "1.5" twice.
std::pair<std::string, std::string> distinctNumberTexts(double a, double b);

/// Test hook: the loader's numeric keys as it reads them. While a recorder is alive, every
/// number(), integer(), unsignedInteger() and vector3() read on its thread appends the full key
/// path and kind, whether or not the key is present, so a test can enumerate every numeric key the
/// loader reads for an input (tests/worlds/ScenarioLoaderNumbersTest.cpp checks each rejects .inf,
/// NaN and 1e308). Recording changes nothing else; recorders nest (the innermost one records).
class NumberKeyRecorder {
 public:
  enum class Kind { Number, Integer, Vector };
  struct Key {
    std::string path;
    Kind kind;
  };
  NumberKeyRecorder();
  ~NumberKeyRecorder();
  NumberKeyRecorder(const NumberKeyRecorder&) = delete;
  NumberKeyRecorder& operator=(const NumberKeyRecorder&) = delete;
  const std::vector<Key>& keys() const { return keys_; }
  /// Called by YamlSection's numeric reads; a no-op when no recorder is alive.
  static void record(const std::string& path, Kind kind);

 private:
  std::vector<Key> keys_;
  NumberKeyRecorder* previous_;
};

struct YamlDocument {
  std::string file;                              ///< for messages
  std::map<std::string, std::string> overrides;  ///< key path -> "--set k=v" text
};

class YamlSection {
 public:
  YamlSection(YAML::Node node, std::string path, std::shared_ptr<const YamlDocument> doc);

  /// The key is present with a (non-null) value.
  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback,
                const NumberRule& rule = NumberRule::any());
  /// A whole number written as one (digits, optional sign): 1.5, 1e3 and .inf are rejected.
  int integer(const std::string& key, int fallback, int min_value, int max_value);
  /// A whole number in [0, 2^64 - 1].
  std::uint64_t unsignedInteger(const std::string& key, std::uint64_t fallback);
  bool boolean(const std::string& key, bool fallback);
  /// A string (valid UTF-8); with `allowed`, one of those.
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed = {});
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback,
                          const NumberRule& rule = NumberRule::any());
  /// A nested mapping (an empty section if the key is absent).
  YamlSection section(const std::string& key);
  /// A sequence of mappings.
  std::vector<YamlSection> sections(const std::string& key);
  /// Throws for every key present but never read, suggesting the closest known key.
  void finish() const;
  /// Keys present in this mapping, in file order.
  std::vector<std::string> keys() const;
  /// True if the value at `key` (or a mapping above it) came from a --set override.
  bool overridden(const std::string& key) const;
  /// Marks a key as read without reading it (it is deliberately ignored).
  void ignore(const std::string& key) { used_.insert(key); }
  /// Names finish() offers as "did you mean" besides the keys read (e.g. a gain table).
  void addKnownKeys(const std::vector<std::string>& names);

  /// Error at `key` (or at this section itself when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string keyPath(const std::string& key) const;
  /// The scalar text at `key` as written ("" if absent or not a scalar), for messages.
  std::string written(const std::string& key) const;

 private:
  YAML::Node child(const std::string& key) const;
  YAML::Node keyNode(const std::string& key) const;
  /// The value at `key`, or an undefined node when absent; throws if it is null.
  YAML::Node value(const std::string& key, const std::string& expected);
  std::string location(const YAML::Node& node, const std::string& key_path) const;
  void rejectDuplicateKeys() const;
  static std::string describe(const YAML::Node& node);

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlDocument> doc_;
  mutable std::set<std::string> used_;
  std::vector<std::string> known_;
};

}  // namespace slungsim
