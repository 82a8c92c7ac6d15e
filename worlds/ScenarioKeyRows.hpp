#pragma once
// Private to worlds/Scenario*Keys.cpp, the files that hold the key tables of ScenarioKeys.hpp:
// the number rules the rows share and the helpers that build the rows that are more than a
// member, a rule and a doc line.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/EnumNames.hpp"
#include "worlds/KeyTable.hpp"

namespace slungsim {
namespace scenario_keys {

inline constexpr double kPi = 3.141592653589793;
inline const NumberRule kTilt = NumberRule::open(-kPi / 2, kPi / 2);
inline const NumberRule kHeading = NumberRule::between(-2 * kPi, 2 * kPi);
inline const NumberRule kPositive = NumberRule::positive();
inline const NumberRule kNonNegative = NumberRule::nonNegative();
inline const NumberRule kAny = NumberRule::any();

/// A text key naming one value of an enum, with its names in order.
template <class S, class E>
Key<S> enumKey(const std::string& name, E S::*member, std::vector<std::string> names,
               std::vector<E> values, const std::string& doc) {
  Key<S> k{name, {}, kAny, doc};
  k.type = KeyType::Text;
  k.choices = names;
  k.read = [member, names, values](YamlSection& s, S& target, const KeyView& key) {
    std::size_t current = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == target.*member) current = i;
    }
    const std::string v = s.text(key.name, names[current], names);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == v) target.*member = values[i];
    }
  };
  k.write = [member, names, values](const S& source) -> std::optional<YAML::Node> {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == source.*member) return yamlScalar(names[i]);
    }
    return std::nullopt;
  };
  return k;
}

/// The same from the enum's one name table (engine/EnumNames.hpp): names and values together.
template <class S, class E, std::size_t N>
Key<S> enumKey(const std::string& name, E S::*member, const EnumNames<E, N>& table,
               const std::string& doc) {
  std::vector<E> values;
  for (const EnumName<E>& e : table) values.push_back(e.value);
  return enumKey<S, E>(name, member, namesOf(table), values, doc);
}

/// A key whose default is not a value of S (it depends on the file).
template <class S>
Key<S> withNote(Key<S> k, const std::string& note) {
  k.default_note = note;
  return k;
}

/// A key written to scenario.yaml only when `when` holds for the resolved value.
template <class S>
Key<S> writtenIf(Key<S> k, std::function<bool(const S&)> when) {
  k.write = [k, when](const S& source) -> std::optional<YAML::Node> {
    if (!when(source)) return std::nullopt;
    Key<S> plain = k;
    plain.write = {};
    return keyValue(source, plain);
  };
  return k;
}

/// A mapping or list key read and written by the section's own code (listed by its sub-table).
template <class S>
Key<S> nested(const std::string& name, KeyType type, std::vector<std::string> kinds,
              std::function<void(YamlSection&, S&)> read,
              std::function<std::optional<YAML::Node>(const S&)> write,
              const std::string& doc = "") {
  Key<S> k{name, {}, kAny, doc};
  k.type = type;
  k.kinds = std::move(kinds);
  k.read = [read](YamlSection& s, S& target, const KeyView&) { read(s, target); };
  k.write = std::move(write);
  return k;
}

/// A mapping of every key of `table` in `source`.
template <class S>
std::optional<YAML::Node> keysNode(const S& source, const KeyTable<S>& table) {
  YAML::Node n(YAML::NodeType::Map);
  writeKeys(n, source, table);
  return n;
}

}  // namespace scenario_keys
}  // namespace slungsim
