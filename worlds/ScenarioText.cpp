#include "worlds/ScenarioText.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <vector>

#include "worlds/InputText.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

const std::string kBom = "\xEF\xBB\xBF";

std::string at(const std::string& file, std::size_t line0, std::size_t column0) {
  return file + ":" + std::to_string(line0 + 1) + ":" + std::to_string(column0 + 1);
}

/// file:line:col of byte `offset` in `text`.
std::string positionOf(const std::string& text, std::size_t offset, const std::string& file) {
  const std::size_t line = std::count(text.begin(), text.begin() + offset, '\n');
  const std::size_t line_start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t column =
      line_start == std::string::npos || offset == 0 ? offset : offset - line_start - 1;
  return at(file, line, column);
}

void checkBytes(const std::string& text, const std::string& file) {
  const std::size_t good = firstInvalidUtf8(text);
  if (good != std::string::npos) {
    throw ScenarioError(
        positionOf(text, good, file), "",
        "the file is not valid UTF-8 (byte " + printable(std::string(1, text[good])) + ")");
  }
  const std::size_t control = firstControlCharacter(text);
  if (control != std::string::npos) {
    throw ScenarioError(positionOf(text, control, file), "",
                        "control character " + printable(std::string(1, text[control])) +
                            " is not allowed in YAML");
  }
  const std::size_t comma = documentStartingWithComma(text);
  if (comma != std::string::npos) {
    throw ScenarioError(positionOf(text, comma, file), "",
                        "YAML syntax error: a document cannot start with ','");
  }
  const std::size_t tag = firstYamlTag(text);
  if (tag != std::string::npos) {
    throw ScenarioError(positionOf(text, tag, file), "",
                        "YAML tags ('!') are not used in scenario files");
  }
  const std::size_t bom = text.find(kBom, 1);
  if (bom != std::string::npos) {
    throw ScenarioError(positionOf(text, bom, file), "",
                        "byte-order mark (U+FEFF) inside the file; only the first character may "
                        "be one");
  }
}

/// Where the second document starts, for a message: its node's mark, else its "---" line.
std::string secondDocumentPosition(const YAML::Node& second, const std::string& text,
                                   const std::string& file) {
  if (second.Mark().line >= 0) return at(file, second.Mark().line, second.Mark().column);
  std::size_t last_marker = std::string::npos;
  std::istringstream lines(text);
  std::string line;
  for (std::size_t i = 0; std::getline(lines, line); ++i) {
    if (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) last_marker = i;
  }
  return at(file, last_marker == std::string::npos ? 0 : last_marker, 0);
}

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
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin, key, std::string("value is not valid YAML: ") + e.msg);
  }
  if (docs.size() != 1) throw ScenarioError(origin, key, "expected one YAML value");
  if (docs[0].IsNull()) {
    throw ScenarioError(origin, key,
                        "expected a value, got null (leave out the --set to keep the file's)");
  }
  return docs[0];
}

}  // namespace

YAML::Node parseScenarioText(const std::string& yaml, const std::string& file) {
  checkBytes(yaml, file);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(at(file, e.mark.line, e.mark.column), "", "YAML syntax error: " + e.msg);
  }
  if (docs.size() > 1) {
    throw ScenarioError(secondDocumentPosition(docs[1], yaml, file), "",
                        "a second YAML document; a scenario is one document (one mapping)");
  }
  const YAML::Node root = docs.empty() ? YAML::Node() : docs[0];
  if (docs.empty() || !root.IsMap()) {
    std::string got = "an empty document";
    if (root.IsSequence()) got = "a list";
    if (root.IsScalar()) got = std::string(1, '"').append(printable(root.Scalar())).append(1, '"');
    const YAML::Mark m = docs.empty() ? YAML::Mark() : root.Mark();
    throw ScenarioError(
        at(file, m.line >= 0 ? m.line : 0, m.column >= 0 ? m.column : 0), "",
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
  if (const auto eq = assignment.find('=');
      eq != std::string::npos &&
      documentStartingWithComma(assignment.substr(eq + 1)) != std::string::npos) {
    throw ScenarioError(origin, assignment.substr(0, eq),
                        "value is not valid YAML: it cannot start with ','");
  }
  if (const auto eq = assignment.find('=');
      eq != std::string::npos && firstYamlTag(assignment.substr(eq + 1)) != std::string::npos) {
    throw ScenarioError(origin, assignment.substr(0, eq),
                        "YAML tags ('!') are not used in scenario values");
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
