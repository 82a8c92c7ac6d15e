#include "worlds/ScenarioSchema.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "controllers/ControllerRegistry.hpp"
#include "text/Suggestions.hpp"
#include "worlds/ScenarioKeys.hpp"

namespace slungsim {
namespace {

/// Unit words of a key's suffix ("mass_kg", "k_alpha_m_s_rad", "q_vx_s2_m2"): the trailing
/// tokens that are units.
bool isUnitToken(const std::string& token) {
  static const std::set<std::string> units = {"1",  "s",    "s2",  "s3",   "m",    "m2", "m3",
                                              "kg", "kgm2", "rad", "rad2", "deg",  "N",  "N2",
                                              "Nm", "Nm2",  "hz",  "Hz",   "ticks"};
  return units.contains(token);
}

std::vector<std::string> tokens(const std::string& key) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = key.find('_', start);
    out.push_back(key.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

/// How many trailing tokens of `key` are its unit (never the first token).
std::size_t unitTokenCount(const std::vector<std::string>& t) {
  std::size_t n = 0;
  while (n + 1 < t.size() && isUnitToken(t[t.size() - 1 - n])) ++n;
  return n;
}

std::string lastName(const std::string& path) {
  return path.substr(path.rfind('.') + 1);
}

std::string escapeCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string domainText(KeyType type, const NumberRule& rule,
                       const std::vector<std::string>& choices) {
  switch (type) {
    case KeyType::Number:
      return rule.expectation();
    case KeyType::Integer:
      return "a whole number in [" + numberText(rule.lo, 17) + ", " + numberText(rule.hi, 17) + "]";
    case KeyType::Unsigned:
      return "a whole number in [0, 18446744073709551615]";
    case KeyType::Boolean:
      return "true or false";
    case KeyType::Text:
      return choices.empty() ? "text" : "one of " + joinNames(choices);
    case KeyType::Vector3:
      return "[x, y, z], each " + rule.expectation();
    case KeyType::List:
      return "a list of mappings";
    case KeyType::Mapping:
      return "a mapping";
  }
  return "";
}

std::string keyUnit(const std::string& key) {
  const std::vector<std::string> t = tokens(lastName(key));
  std::string unit;
  for (std::size_t i = t.size() - unitTokenCount(t); i < t.size(); ++i) {
    unit += (unit.empty() ? "" : "_") + t[i];
  }
  return unit;
}

std::string keyStem(const std::string& key) {
  const std::vector<std::string> t = tokens(key);
  const std::size_t n = unitTokenCount(t);
  std::string stem;
  for (std::size_t i = 0; i + n < t.size(); ++i) stem += (i == 0 ? "" : "_") + t[i];
  return stem;
}

std::string suggestKey(const std::string& word, const std::vector<std::string>& known) {
  const std::string stem = keyStem(word);
  for (const std::string& k : known) {  // the unit suffix missing or wrong
    if (keyStem(k) == stem && k != word) return k;
  }
  const std::string unit = keyUnit(word);
  std::vector<std::string> same_unit;
  for (const std::string& k : known) {
    if (unit.empty() || keyUnit(k) == unit) same_unit.push_back(k);
  }
  return closestMatch(word, same_unit);
}

std::vector<KeyInfo> scenarioSchema() {
  std::vector<KeyInfo> out;
  for (const ScenarioSection& section : scenarioSections()) {
    const std::vector<KeyInfo> keys = section.keys();
    out.insert(out.end(), keys.begin(), keys.end());
  }
  for (const ControllerEntry& e : ControllerRegistry::builtIn().entries()) {
    for (const GainSpec& g : e.gains) {
      KeyInfo info;
      info.path = controllerKeys().path + ".gains." + g.name;
      info.type = KeyType::Number;
      info.default_text = roundTripText(g.default_value);
      info.domain = g.domain.expectation();
      info.kinds = controllerKeys().path + ".name: " + e.name;
      info.doc = g.description;
      out.push_back(info);
    }
  }
  for (KeyInfo& info : out) info.unit = keyUnit(lastName(info.path));
  return out;
}

std::vector<std::string> schemaSections() {
  std::vector<std::string> out;
  for (const KeyInfo& info : scenarioSchema()) {
    const std::size_t dot = info.path.find('.');
    std::string section = dot == std::string::npos ? "" : info.path.substr(0, dot);
    if (section == "controller" && info.path.find(".gains.") != std::string::npos) {
      section = "controller.gains";
    }
    if (std::find(out.begin(), out.end(), section) == out.end()) out.push_back(section);
  }
  return out;
}

std::string schemaMarkdownTable(const std::string& section) {
  std::string out =
      "| key | unit | default | domain | kinds | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyInfo& info : scenarioSchema()) {
    const bool gain = info.path.find(".gains.") != std::string::npos;
    std::string key;
    if (section.empty()) {
      if (info.path.find('.') != std::string::npos) continue;
      key = info.path;
    } else {
      if (info.path.rfind(section + ".", 0) != 0 || gain != (section == "controller.gains")) {
        continue;
      }
      key = info.path.substr(section.size() + 1);
    }
    out += "| `" + key + "` | " + info.unit + " | " + escapeCell(info.default_text) + " | " +
           escapeCell(info.domain) + " | " + escapeCell(info.kinds) + " | " + escapeCell(info.doc) +
           " |\n";
  }
  return out;
}

std::string schemaMarkdown() {
  std::string out =
      "# Scenario keys\n\nEvery key of a scenario file (worlds/README.md has the rules around "
      "them); generated by `slungsim schema` from the key tables.\n";
  for (const std::string& section : schemaSections()) {
    out += "\n## " + (section.empty() ? std::string("top level") : "`" + section + "`") + "\n\n";
    out += schemaMarkdownTable(section);
  }
  return out;
}

std::string schemaJson() {
  static const char* kTypes[] = {"number", "integer", "unsigned", "boolean",
                                 "text",   "vector3", "list",     "mapping"};
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();
  for (const KeyInfo& info : scenarioSchema()) {
    keys.push_back({{"path", info.path},
                    {"type", kTypes[static_cast<int>(info.type)]},
                    {"unit", info.unit},
                    {"default", info.default_text},
                    {"domain", info.domain},
                    {"kinds", info.kinds},
                    {"doc", info.doc}});
  }
  return keys.dump(2) + "\n";
}

std::string resolvedScenarioYaml(const Scenario& scenario) {
  YAML::Node root(YAML::NodeType::Map);
  for (const ScenarioSection& section : scenarioSections()) section.write(root, scenario);
  YAML::Emitter out;
  out << root;
  return "# The fully resolved scenario of this run (every key, defaults filled in, overrides\n"
         "# applied): `slungsim run RUN_DIR/scenario.yaml` runs it again.\n" +
         std::string(out.c_str()) + "\n";
}

}  // namespace slungsim
