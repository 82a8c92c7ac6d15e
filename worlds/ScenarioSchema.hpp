#pragma once
// Every scenario key as data (the tables are in worlds/Scenario*Keys.cpp, read through
// worlds/KeyTable.hpp): what `slungsim schema` prints, what the key tables of worlds/README.md
// and fuzz/scenario.dict are checked against, what "did you mean" offers, and how a run's
// fully resolved scenario.yaml is written.

#include <string>
#include <vector>

#include "controllers/NumberRule.hpp"

namespace slungsim {

struct Scenario;

enum class KeyType { Number, Integer, Unsigned, Boolean, Text, Vector3, List, Mapping };

/// One key as `slungsim schema` lists it.
struct KeyInfo {
  std::string path;  ///< "payload.mass_kg"; inside a list "wind.gusts[].onset_s"
  KeyType type = KeyType::Number;
  std::string unit;          ///< from the key's unit suffix ("kg", "m/s"); "" when none
  std::string default_text;  ///< as YAML ("0.1", "[0, 0, 0]", ".inf")
  std::string domain;        ///< "a number in (0, 1e+06]", "one of rod, chain, cable"
  std::string kinds;         ///< "payload.kind: rod" when only some kinds have it
  std::string doc;
};

/// "a number in (0, 1e+06]", "a whole number in [0, 1000]", "true or false", "one of a, b".
std::string domainText(KeyType type, const NumberRule& rule,
                       const std::vector<std::string>& choices);

/// Every scenario key, in document order, then every controller's gains
/// (controller.gains.<gain>, kinds "controller.name: <law>").
std::vector<KeyInfo> scenarioSchema();

/// `slungsim schema`: one Markdown table per section / a JSON array of the rows.
std::string schemaMarkdown();
std::string schemaJson();
/// The Markdown table of one section ("payload", "wind.mean", "" for the top level), as
/// worlds/README.md holds it between `<!-- schema: SECTION -->` and `<!-- /schema -->`.
std::string schemaMarkdownTable(const std::string& section);
/// The sections schemaMarkdownTable knows, in document order.
std::vector<std::string> schemaSections();

/// The unit suffix as written: "kg" for "mass_kg", "m_s" (m/s) for "speed_m_s", "1_rad2" for
/// "q_alpha_1_rad2", "" for "friction".
std::string keyUnit(const std::string& key);
/// The key without its unit suffix: "mass" for "mass_kg", "k_alpha" for "k_alpha_m_s_rad".
std::string keyStem(const std::string& key);
/// The known key `word` most likely stands for, or "": one with the same stem (the unit suffix
/// missing or wrong: "mass" -> "mass_kg"), else the nearest spelling among the keys with the same
/// unit suffix (a key of another unit is another quantity: with the lqr gains, "k_alpha_m_s_rad"
/// suggests nothing rather than "q_alpha_1_rad2").
std::string suggestKey(const std::string& word, const std::vector<std::string>& known);

/// The fully resolved scenario as YAML: every key of the schema that the scenario's kinds own,
/// defaults filled in, overrides applied, the controller's every gain; loading it gives the same
/// Scenario (numbers in shortest round-trip form).
std::string resolvedScenarioYaml(const Scenario& scenario);

}  // namespace slungsim
