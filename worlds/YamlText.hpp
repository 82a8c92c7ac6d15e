#pragma once
// The one way text becomes YAML in slungsim. Scenario files, --set values (the CLI's, an
// experiment's swept values and the Python overrides all become --set text) and experiment files
// all go through parseYamlText; nothing else calls yaml-cpp's parser.
//
// Why: yaml-cpp 0.7 (Debian 12's) hangs or allocates until the process dies on some invalid
// YAML, and each patch for one trigger left others (a NUL byte, a leading ',', a malformed tag,
// a ',' after a complete node: four classes found so far). The text is therefore checked, in
// order, by
//   1. limits: at most kMaxBytes bytes;
//   2. the bytes: valid UTF-8, no control character YAML forbids, a byte-order mark only as the
//      first character of a file (never in a value);
//   3. libfyaml, a parser fuzzed upstream (OSS-Fuzz), on its event stream: any syntax error, a
//      tag, nesting deeper than kMaxDepth or more than kMaxNodes nodes stop it at once;
//   4. only then yaml-cpp, which builds the tree the loader reads (YAML::Node, with marks), and
//      only on text libfyaml parsed as exactly one document, through YAML::Load (a single
//      document pass). yaml-cpp's LoadAll, whose document loop is the defect (see YamlText.cpp),
//      is never called.
// Every rejection is a ScenarioError with file:line:col (or the --set text and its key, with the
// line:col inside the value), which the programs turn into exit 2.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace slungsim {

/// Where YAML text came from: a file, or the value of one --set override.
struct YamlOrigin {
  std::string name;   ///< the file name (messages say name:line:col), or "--set key=value"
  std::string key;    ///< a value's key path; empty for a file
  std::string kinds;  ///< for messages: "scenario files", "experiment files", "scenario values"

  bool isValue() const { return !key.empty(); }
  static YamlOrigin file(std::string name, std::string kinds) {
    return {std::move(name), "", std::move(kinds)};
  }
  static YamlOrigin value(std::string set_text, std::string key) {
    return {std::move(set_text), std::move(key), "scenario values"};
  }
};

/// What the text held: its document count, and the one document when there is exactly one.
struct YamlText {
  static constexpr std::size_t kMaxBytes = std::size_t{1} << 20;  ///< 1 MiB, 250 x any shipped file
  static constexpr int kMaxDepth = 32;  ///< nested lists/mappings; shipped files use at most 6
  static constexpr std::size_t kMaxNodes = 20000;  ///< 100 x the largest shipped world (177)

  std::size_t documents = 0;
  /// The document (yaml-cpp's tree, with marks) when documents == 1; undefined otherwise.
  YAML::Node root;
  /// 0-based line and column of the second document's first node (or its "---") when
  /// documents > 1.
  int second_line0 = 0;
  int second_column0 = 0;
};

/// Checks `text` and parses it (see the top of this file). Throws ScenarioError, positioned, for
/// anything but well-formed YAML within the limits; more than one document is not an error here
/// (the caller words it), and is never given to yaml-cpp.
YamlText parseYamlText(std::string_view text, const YamlOrigin& origin);

}  // namespace slungsim
