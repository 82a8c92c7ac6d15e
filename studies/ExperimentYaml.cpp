#include "studies/ExperimentYaml.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/Telemetry.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim::experiment_yaml {
namespace {

/// What a value stands for, to find one listed twice: a number by the double the scenario loader
/// reads from it (0.1, 0.10 and 1e-1 are one value), lists and mappings entry by entry, any
/// other text as written.
std::string canonicalValue(const YAML::Node& n) {
  if (n.IsScalar()) {
    std::istringstream in(n.Scalar());
    double v = 0.0;
    in >> v;
    if (!in.fail() && in.eof() && std::isfinite(v)) return "n:" + formatNumber(v);
    return "t:" + n.Scalar();
  }
  std::string out = n.IsMap() ? "{" : "[";
  for (auto it = n.begin(); it != n.end(); ++it) {
    out += n.IsMap() ? canonicalValue(it->first) + ":" + canonicalValue(it->second)
                     : canonicalValue(*it);
    out += ",";
  }
  return out + (n.IsMap() ? "}" : "]");
}

}  // namespace

std::string Where::at(const YAML::Node& node) const {
  if (node && node.Mark().line >= 0) {
    return positionText(file_, node.Mark().line, node.Mark().column);
  }
  return file_;
}

void Where::fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
  throw ScenarioError(at(node), key, message);
}

std::string describe(const YAML::Node& n) {
  if (!n || !n.IsDefined()) return "nothing";
  if (n.IsNull()) return "null";
  if (n.IsScalar()) return "\"" + n.Scalar() + "\"";
  return n.IsSequence() ? "a list" : "a mapping";
}

std::string valueText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

std::vector<std::pair<YAML::Node, YAML::Node>> entries(const YAML::Node& map, const Where& where,
                                                       const std::string& path) {
  if (!map.IsMap()) where.fail(map, path, "expected a mapping, got " + describe(map));
  std::vector<std::pair<YAML::Node, YAML::Node>> out;
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (auto it = seen.find(key); it != seen.end()) {
      where.fail(kv.first, path.empty() ? key : path + "." + key,
                 "duplicate key (first at " + where.at(it->second) + ")");
    }
    seen.emplace(key, kv.first);
    out.emplace_back(kv.first, kv.second);
  }
  return out;
}

std::uint64_t parseUnsigned(const YAML::Node& n, const Where& where, const std::string& key,
                            std::uint64_t max_value) {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  std::uint64_t v = 0;
  bool ok = !s.empty() && s.size() <= 20 &&
            std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (ok) {
    std::istringstream in(s);
    ok = static_cast<bool>(in >> v) && v <= max_value;
  }
  if (!ok) {
    where.fail(
        n, key,
        "expected a whole number in [0, " + std::to_string(max_value) + "], got " + describe(n));
  }
  return v;
}

double parseNumber(const YAML::Node& n, const Where& where, const std::string& key) {
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    std::istringstream in(n.Scalar());
    in >> v;
    ok = !in.fail() && in.eof() && std::isfinite(v);
  }
  if (!ok) where.fail(n, key, "expected a finite number, got " + describe(n));
  return v;
}

void checkKeyPath(const YAML::Node& n, const Where& where, const std::string& context) {
  const std::string key = n.Scalar();
  const bool ok = !key.empty() && key.front() != '.' && key.back() != '.' &&
                  key.find("..") == std::string::npos &&
                  std::all_of(key.begin(), key.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
                  });
  if (!ok) where.fail(n, context, "'" + key + "' is not a key path like payload.mass_kg");
}

std::vector<std::string> valueList(const YAML::Node& n, const Where& where,
                                   const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) {
    where.fail(n, key, "expected a non-empty list of values, got " + describe(n));
  }
  std::vector<std::string> values;
  for (const auto& v : n) {
    if (!v.IsDefined() || v.IsNull()) where.fail(v, key, "a value may not be empty or null");
    values.push_back(valueText(v));
  }
  return values;
}

void rejectRepeatedValues(const YAML::Node& list, const Where& where, const std::string& key) {
  std::map<std::string, YAML::Node> first;
  for (const auto& v : list) {
    const auto [it, fresh] = first.emplace(canonicalValue(v), v);
    if (!fresh) {
      where.fail(v, key,
                 "value " + valueText(v) + " is listed twice (as " + valueText(it->second) +
                     " at " + where.at(it->second) + "): the runs would be identical");
    }
  }
}

void rejectRepeatedZipEntries(const std::vector<YAML::Node>& lists, const Where& where,
                              const std::string& key) {
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < lists.front().size(); ++i) {
    std::string entry;
    for (const YAML::Node& list : lists) entry += canonicalValue(list[i]) + ";";
    const auto [it, fresh] = first.emplace(entry, i);
    if (!fresh) {
      where.fail(lists.front()[i], key,
                 "entry " + std::to_string(i + 1) + " of the group repeats entry " +
                     std::to_string(it->second + 1) + " (at " +
                     where.at(lists.front()[it->second]) +
                     ") in every list: the runs would be identical");
    }
  }
}

}  // namespace slungsim::experiment_yaml
