#include "worlds/ScenarioText.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <vector>

#include "worlds/InputText.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/YamlText.hpp"

namespace slungsim {
namespace {

const std::string kBom = "\xEF\xBB\xBF";

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (!path.empty() && path.back() == '.') parts.emplace_back();
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

YAML::Node parseOverrideValue(const std::string& text, const std::string& origin,
                              const std::string& key) {
  if (text.find_first_not_of(" \t") == std::string::npos) {
    throw ScenarioError(origin, key,
                        "empty value; give a value (leave out the --set to keep the file's)");
  }
  const YamlText parsed = parseYamlText(text, YamlOrigin::value(origin, key));
  if (parsed.documents != 1) throw ScenarioError(origin, key, "expected one YAML value");
  if (parsed.root.IsNull()) {
    throw ScenarioError(origin, key,
                        "expected a value, got null (leave out the --set to keep the file's)");
  }
  return parsed.root;
}

}  // namespace

YAML::Node parseScenarioText(const std::string& yaml, const std::string& file) {
  const YamlText parsed = parseYamlText(yaml, YamlOrigin::file(file, "scenario files"));
  if (parsed.documents > 1) {
    throw ScenarioError(positionText(file, parsed.second_line0, parsed.second_column0), "",
                        "a second YAML document; a scenario is one document (one mapping)");
  }
  const YAML::Node root = parsed.root;
  if (parsed.documents == 0 || !root.IsMap()) {
    std::string got = "an empty document";
    if (root.IsSequence()) got = "a list";
    if (root.IsScalar()) got = std::string(1, '"').append(printable(root.Scalar())).append(1, '"');
    const YAML::Mark m = parsed.documents == 0 ? YAML::Mark() : root.Mark();
    throw ScenarioError(
        positionText(file, m.line >= 0 ? m.line : 0, m.column >= 0 ? m.column : 0), "",
        "expected a mapping of keys at the top level (key: value lines), got " + got);
  }
  return root;
}

namespace {

/// The list element `parts[i]` indexes in `list`; throws naming the list if it has none.
std::size_t listIndex(const YAML::Node& list, const std::vector<std::string>& parts, std::size_t i,
                      const std::string& origin, const std::string& key) {
  std::string parent = parts[0];
  for (std::size_t j = 1; j < i; ++j) parent += "." + parts[j];
  if (!list.IsSequence()) {
    throw ScenarioError(origin, key,
                        "'" + parent + "' is not a list here; set the whole list, e.g. --set " +
                            parent + "=[{...}]");
  }
  std::size_t index = 0;
  const std::string& s = parts[i];
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), index);
  if (ec != std::errc() || end != s.data() + s.size() || index >= list.size()) {
    throw ScenarioError(origin, key,
                        "list index " + s + " out of range ('" + parent + "' has " +
                            std::to_string(list.size()) + " elements)");
  }
  return index;
}

}  // namespace

void applyOverride(YAML::Node& root, const std::string& assignment, YamlDocument& doc) {
  const std::string origin = "--set " + printable(assignment);
  if (!isValidUtf8(assignment)) throw ScenarioError(origin, "", "not valid UTF-8 text");
  if (firstControlCharacter(assignment) != std::string::npos) {
    throw ScenarioError(origin, "", "contains a control character, not allowed in YAML");
  }
  if (assignment.find(kBom) != std::string::npos) {
    throw ScenarioError(origin, "", "contains a byte-order mark (U+FEFF)");
  }
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(origin, "", "expected key.path=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::vector<std::string> parts = splitPath(key);
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    throw ScenarioError(origin, key, "empty path segment");
  }
  const YAML::Node value = parseOverrideValue(assignment.substr(eq + 1), origin, key);
  // yaml-cpp's Node::operator= assigns through to the referenced node; rebinding the cursor
  // must use reset(). A numeric segment indexes an existing list; a list is set as a whole.
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (i > 0 && isIndex(parts[i])) {
      next.reset(node[listIndex(node, parts, i, origin, key)]);
    } else {
      if (!node.IsMap() && !node.IsNull() && node.IsDefined()) {
        throw ScenarioError(origin, key, "'" + parts[i - 1] + "' is not a mapping");
      }
      next.reset(node[parts[i]]);
      if (!next.IsDefined() || next.IsNull()) {
        node[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next.reset(node[parts[i]]);
      }
    }
    node.reset(next);
  }
  if (parts.size() > 1 && isIndex(parts.back())) {
    node[listIndex(node, parts, parts.size() - 1, origin, key)] = value;
  } else {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw ScenarioError(origin, key, "parent is not a mapping");
    }
    node[parts.back()] = value;
  }
  doc.overrides[key] = origin;
}

}  // namespace slungsim
