// ScenarioText: one UTF-8 YAML document with a mapping at the top, and --set overrides that can
// neither reset a key to its default nor crash on a huge list index.

#include "worlds/ScenarioText.hpp"

#include <gtest/gtest.h>

#include "worlds/ScenarioLoader.hpp"

namespace slungsim {
namespace {

std::string errorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    ScenarioLoader::loadString(yaml, "t.yaml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScenarioText, TopLevelThatIsNotAMappingHasAPosition) {
  const std::string expected =
      "expected a mapping of keys at the top level (key: value lines), got ";
  EXPECT_EQ(errorOf("just words\n"), "t.yaml:1:1: " + expected + "\"just words\"");
  EXPECT_EQ(errorOf("\n- a\n- b\n"), "t.yaml:2:1: " + expected + "a list");
  EXPECT_EQ(errorOf(""), "t.yaml:1:1: " + expected + "an empty document");
  EXPECT_EQ(errorOf("# nothing but a comment\n"), "t.yaml:1:1: " + expected + "an empty document");
}

TEST(ScenarioText, AControlCharacterIsRejectedBeforeYamlCppSeesIt) {
  // The fuzzer's finding: a NUL byte in a comment made yaml-cpp 0.7 loop (a 12 s timeout).
  const std::string nul = std::string("duration_s: 2\n# a ") + '\0' + " comment\nname: a\n";
  EXPECT_EQ(errorOf(nul), "t.yaml:2:5: control character \\x00 is not allowed in YAML");
  EXPECT_NE(errorOf("name: a\x01b\n").find("t.yaml:1:8: control character"), std::string::npos);
  EXPECT_NE(errorOf("name: a\n", {std::string("name=x") + '\0' + "y"}).find("control character"),
            std::string::npos);
  EXPECT_EQ(errorOf("name: a\t# tab is fine\r\n"), "no error");
}

TEST(ScenarioText, ADocumentStartingWithACommaIsAPositionedSyntaxError) {
  // The fuzzer's finding: yaml-cpp 0.7 allocates without bound on such a document (bad_alloc
  // after 22 GB); libfyaml rejects it first (worlds/YamlText.hpp), at the ','.
  const std::string message = "YAML syntax error: did not find expected node content at ','";
  EXPECT_EQ(errorOf("# comment\n\n  ,x\n"), "t.yaml:3:3: " + message);
  EXPECT_EQ(errorOf("name: a\n---\n,\n"), "t.yaml:3:1: " + message);
  EXPECT_EQ(errorOf("--- ,\n"), "t.yaml:1:5: " + message);
  EXPECT_EQ(errorOf("name: a\n", {"name=,"}),
            "--set name=,: key 'name': value is not valid YAML: did not find expected node "
            "content at ',' (at 1:1 of the value)");
  // a comma inside a flow list spanning lines is fine, even indented no deeper than its key
  EXPECT_EQ(errorOf("initial:\n  position_m: [1\n  , 2, 3]\n"), "no error");
}

TEST(ScenarioText, YamlTagsAreRejectedBeforeYamlCppSeesThem) {
  // The fuzzer's finding: a malformed tag made yaml-cpp 0.7 allocate without bound. libfyaml
  // reports every tag (worlds/YamlText.hpp), at its '!'.
  EXPECT_EQ(errorOf("!hover_x:'''''.'''\n"),
            "t.yaml:1:1: YAML tags ('!') are not used in scenario files");
  EXPECT_EQ(errorOf("name: !str a\n"),
            "t.yaml:1:7: YAML tags ('!') are not used in scenario files");
  EXPECT_NE(errorOf("name: a\n", {"name=!x"}).find("YAML tags"), std::string::npos);
  // '!' inside text, quotes and comments is text
  EXPECT_EQ(errorOf("name: wow!\ndescription: \"! not a tag\" # !comment\n"), "no error");
  EXPECT_EQ(errorOf("description: 'it''s !fine'\n"), "no error");
}

TEST(ScenarioText, ASecondDocumentIsRejected) {
  EXPECT_EQ(errorOf("name: a\n---\nname: b\n"),
            "t.yaml:3:1: a second YAML document; a scenario is one document (one mapping)");
  // an empty second document: its "---"
  EXPECT_EQ(errorOf("name: a\n---\n"),
            "t.yaml:2:1: a second YAML document; a scenario is one document (one mapping)");
}

TEST(ScenarioText, DuplicateKeysAreRejectedNotFirstWins) {
  EXPECT_EQ(errorOf("duration_s: 30\nname: a\nduration_s: 20\n"),
            "t.yaml:3:1: key 'duration_s': duplicate key (first given at t.yaml:1:1); give each "
            "key once");
  EXPECT_NE(errorOf("wind:\n  gusts:\n    - {onset_s: 1, duration_s: 2, onset_s: 3}\n")
                .find("t.yaml:3:35: key 'wind.gusts.0.onset_s': duplicate key"),
            std::string::npos);
}

TEST(ScenarioText, ByteOrderMarkOnlyAsTheFirstCharacter) {
  EXPECT_EQ(ScenarioLoader::loadString("\xEF\xBB\xBF"
                                       "duration_s: 2\n",
                                       "t")
                .setup.sim.duration_s,
            2.0);
  EXPECT_EQ(errorOf("name: a\nduration_s: \xEF\xBB\xBF\n"),
            "t.yaml:2:13: byte-order mark (U+FEFF) inside the file; only the first character may "
            "be one");
}

TEST(ScenarioText, FileBytesMustBeUtf8) {
  EXPECT_EQ(errorOf("name: a\n# caf\xe9\n"),
            "t.yaml:2:6: the file is not valid UTF-8 (byte \\xe9)");
}

TEST(ScenarioText, EmptyNullOrBomSetValuesDoNotResetTheKey) {
  const std::string yaml = "duration_s: 30\n";
  EXPECT_EQ(errorOf(yaml, {"duration_s="}),
            "--set duration_s=: key 'duration_s': empty value; give a value (leave out the --set "
            "to keep the file's)");
  EXPECT_EQ(errorOf(yaml, {"duration_s=~"}),
            "--set duration_s=~: key 'duration_s': expected a value, got null (leave out the --set "
            "to keep the file's)");
  EXPECT_NE(errorOf(yaml, {"duration_s=null"}).find("got null"), std::string::npos);
  EXPECT_EQ(errorOf(yaml, {"duration_s=\xEF\xBB\xBF"}),
            "--set duration_s=\xEF\xBB\xBF: contains a byte-order mark (U+FEFF)");
  // ... and the same in the file: `key:` with no value is not "use the default"
  EXPECT_EQ(errorOf("duration_s:\n"),
            "t.yaml:1:1: key 'duration_s': expected a number in (0, 1e+07], got null (remove the "
            "key to use the default)");
}

TEST(ScenarioText, HugeListIndexIsAPositionedError) {
  EXPECT_EQ(errorOf("name: t\n", {"initial.position_m.99999999999999999999=1"}),
            "--set initial.position_m.99999999999999999999=1: key "
            "'initial.position_m.99999999999999999999': 'initial.position_m' is not a list here; "
            "set the whole list, e.g. --set initial.position_m=[{...}]");
  EXPECT_EQ(
      errorOf("initial: {position_m: [1, 2, 3]}\n", {"initial.position_m.99999999999999999999=1"}),
      "--set initial.position_m.99999999999999999999=1: key "
      "'initial.position_m.99999999999999999999': list index 99999999999999999999 out of "
      "range ('initial.position_m' has 3 elements)");
}

TEST(ScenarioText, SetTextMustBeUtf8) {
  EXPECT_EQ(errorOf("name: t\n", {"name=\xff"}), "--set name=\\xff: not valid UTF-8 text");
}

}  // namespace
}  // namespace slungsim
