#pragma once
// The scenario schema as data: one table per YAML section, each row a key with the member it
// fills, its domain, its doc line and the kinds that own it. The loader reads through the tables
// (readKeys), scenario.yaml is written from them (writeKeys), and `slungsim schema`, the key
// tables of worlds/README.md and fuzz/scenario.dict are generated from them (ScenarioSchema.hpp).
// Defaults are never written here: a row's default is its member in a default-constructed struct.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "worlds/ScenarioSchema.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {

/// The last name of a table's path: "mean" for "wind.mean", "arms" for "vehicle.rotors.arms[]".
std::string sectionName(const std::string& table_path);

template <class S>
using KeyMember = std::variant<std::monostate, double S::*, int S::*, bool S::*,
                               Eigen::Vector3d S::*, std::uint64_t S::*, std::string S::*>;

/// What a custom key's reader sees of its row.
struct KeyView {
  const std::string& name;
  const NumberRule& rule;
  const std::vector<std::string>& choices;
};

/// One key of a section whose values live in a struct S.
template <class S>
struct Key {
  // A constructor, not an aggregate: GCC 12 has an internal compiler error on the aggregate's
  // std::function members inside the tables' nested braces.
  Key(std::string name_, KeyMember<S> member_, NumberRule rule_ = {}, std::string doc_ = "",
      std::vector<std::string> kinds_ = {}, std::vector<std::string> choices_ = {})
      : name(std::move(name_)),
        member(member_),
        rule(rule_),
        doc(std::move(doc_)),
        kinds(std::move(kinds_)),
        choices(std::move(choices_)) {}

  std::string name;     ///< the key inside its section, with its unit suffix
  KeyMember<S> member;  ///< the field it fills; monostate: a custom key (read/write below)
  NumberRule rule;      ///< any() by default; numbers, each vector component, integer bounds
  std::string doc;      ///< one line
  std::vector<std::string> kinds;    ///< kinds owning it (empty: every kind)
  std::vector<std::string> choices;  ///< a text key's values
  /// Custom keys: how the loader reads it (after the member keys before it in the table)...
  std::function<void(YamlSection&, S&, const KeyView&)> read;
  /// ... and its resolved value for scenario.yaml (nullopt: not written).
  std::function<std::optional<YAML::Node>(const S&)> write;
  KeyType type = KeyType::Number;  ///< for custom keys; member keys take it from the member
  /// Shown as the default of a custom key whose default is not a value of S ("file stem").
  std::string default_note = {};
  /// Shown as the domain when the rule depends on other keys ("below the control period").
  std::string domain_note = {};
};

template <class S>
struct KeyTable {
  std::string path;  ///< "payload", "wind.mean", "" for the top level, "wind.gusts[]" for lists
  std::vector<Key<S>> keys;
  /// The kind selector whose values `Key::kinds` names ("payload.kind"), if any.
  std::string kind_key = {};

  const Key<S>& key(const std::string& name) const {
    for (const Key<S>& k : keys) {
      if (k.name == name) return k;
    }
    throw std::logic_error("no key " + name + " in table " + path);
  }
};

/// The name of the key that fills `member` (so a cross-field check names a key without spelling
/// it again).
template <class S, class M>
const std::string& nameOf(const KeyTable<S>& table, M S::*member) {
  for (const Key<S>& k : table.keys) {
    if (const auto* m = std::get_if<M S::*>(&k.member); m != nullptr && *m == member) return k.name;
  }
  throw std::logic_error("no key for this member in table " + table.path);
}
/// The name of the first custom key (no member) of `type`: the layout text, the arms list.
template <class S>
const std::string& nameOfCustom(const KeyTable<S>& table, KeyType type) {
  for (const Key<S>& k : table.keys) {
    if (std::holds_alternative<std::monostate>(k.member) && k.type == type) return k.name;
  }
  throw std::logic_error("no custom key of this type in table " + table.path);
}
/// Its full path ("payload.alpha_limit.angle_rad").
template <class S, class M>
std::string pathOf(const KeyTable<S>& table, M S::*member) {
  return table.path.empty() ? nameOf(table, member) : table.path + "." + nameOf(table, member);
}

/// Opens the section of `table` under `parent`, reads the keys `kind` owns into `target`, and
/// rejects unread keys; the section is returned for the checks that span keys.
template <class S>
YamlSection readSection(YamlSection& parent, S& target, const KeyTable<S>& table,
                        const std::string& kind = "");

inline bool ownedBy(const std::vector<std::string>& kinds, const std::string& kind) {
  return kinds.empty() || kind.empty() ||
         std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

/// A scalar node holding `text` (emitted plain when YAML allows, quoted otherwise).
inline YAML::Node yamlScalar(const std::string& text) {
  return YAML::Node(text);
}
inline YAML::Node yamlVector(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) n.push_back(roundTripText(v[i]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

/// Reads the keys of `table` that `kind` owns into `target` (fallbacks: its current values).
template <class S>
void readKeys(YamlSection& s, S& target, const KeyTable<S>& table, const std::string& kind = "") {
  for (const Key<S>& k : table.keys) {
    if (!ownedBy(k.kinds, kind)) continue;
    if (k.read) {
      k.read(s, target, KeyView{k.name, k.rule, k.choices});
      continue;
    }
    std::visit(
        [&](auto m) {
          using M = decltype(m);
          if constexpr (std::is_same_v<M, double S::*>) {
            target.*m = s.number(k.name, target.*m, k.rule);
          } else if constexpr (std::is_same_v<M, int S::*>) {
            target.*m = s.integer(k.name, target.*m, static_cast<int>(k.rule.lo),
                                  static_cast<int>(k.rule.hi));
          } else if constexpr (std::is_same_v<M, bool S::*>) {
            target.*m = s.boolean(k.name, target.*m);
          } else if constexpr (std::is_same_v<M, Eigen::Vector3d S::*>) {
            target.*m = s.vector3(k.name, target.*m, k.rule);
          } else if constexpr (std::is_same_v<M, std::uint64_t S::*>) {
            target.*m = s.unsignedInteger(k.name, target.*m);
          } else if constexpr (std::is_same_v<M, std::string S::*>) {
            target.*m = s.text(k.name, target.*m, k.choices);
          }
        },
        k.member);
  }
}

template <class S>
YamlSection readSection(YamlSection& parent, S& target, const KeyTable<S>& table,
                        const std::string& kind) {
  YamlSection s = parent.section(sectionName(table.path));
  readKeys(s, target, table, kind);
  s.finish();
  return s;
}

/// The value of key `k` in `source`, as scenario.yaml writes it (nullopt: not written).
template <class S>
std::optional<YAML::Node> keyValue(const S& source, const Key<S>& k) {
  if (k.write) return k.write(source);
  std::optional<YAML::Node> out;
  std::visit(
      [&](auto m) {
        using M = decltype(m);
        if constexpr (std::is_same_v<M, double S::*>) {
          out = yamlScalar(roundTripText(source.*m));
        } else if constexpr (std::is_same_v<M, int S::*> || std::is_same_v<M, std::uint64_t S::*>) {
          out = yamlScalar(std::to_string(source.*m));
        } else if constexpr (std::is_same_v<M, bool S::*>) {
          out = yamlScalar(source.*m ? "true" : "false");
        } else if constexpr (std::is_same_v<M, Eigen::Vector3d S::*>) {
          out = yamlVector(source.*m);
        } else if constexpr (std::is_same_v<M, std::string S::*>) {
          out = yamlScalar(source.*m);
        }
      },
      k.member);
  return out;
}

/// Writes the keys of `table` that `kind` owns from `source` into the mapping `node`.
template <class S>
void writeKeys(YAML::Node node, const S& source, const KeyTable<S>& table,
               const std::string& kind = "") {
  for (const Key<S>& k : table.keys) {
    if (!ownedBy(k.kinds, kind)) continue;
    if (std::optional<YAML::Node> v = keyValue(source, k)) node[k.name] = *v;
  }
}

/// The rows `slungsim schema` lists for `table` (defaults from a default-constructed S).
template <class S>
std::vector<KeyInfo> keyInfos(const KeyTable<S>& table, const S& defaults = S{}) {
  std::vector<KeyInfo> out;
  for (const Key<S>& k : table.keys) {
    KeyInfo info;
    info.path = table.path.empty() ? k.name : table.path + "." + k.name;
    info.doc = k.doc;
    info.type = k.type;
    std::visit(
        [&](auto m) {
          using M = decltype(m);
          if constexpr (std::is_same_v<M, double S::*>) info.type = KeyType::Number;
          if constexpr (std::is_same_v<M, int S::*>) info.type = KeyType::Integer;
          if constexpr (std::is_same_v<M, bool S::*>) info.type = KeyType::Boolean;
          if constexpr (std::is_same_v<M, Eigen::Vector3d S::*>) info.type = KeyType::Vector3;
          if constexpr (std::is_same_v<M, std::uint64_t S::*>) info.type = KeyType::Unsigned;
          if constexpr (std::is_same_v<M, std::string S::*>) info.type = KeyType::Text;
        },
        k.member);
    info.domain = k.domain_note.empty() ? domainText(info.type, k.rule, k.choices) : k.domain_note;
    if (!k.default_note.empty()) {
      info.default_text = k.default_note;
    } else {
      Key<S> value = k;  // a member key's default is its member, even where scenario.yaml omits it
      if (!std::holds_alternative<std::monostate>(k.member)) value.write = nullptr;
      if (std::optional<YAML::Node> v = keyValue(defaults, value)) {
        info.default_text = YAML::Dump(*v);
      }
    }
    if (!k.kinds.empty()) {
      std::string kinds;
      for (const std::string& kind : k.kinds) kinds += (kinds.empty() ? "" : ", ") + kind;
      info.kinds = table.kind_key + ": " + kinds;
    }
    out.push_back(info);
  }
  return out;
}

}  // namespace slungsim
