// YamlSection: integers parsed as integers, every number inside its domain, null and duplicate
// keys rejected, text checked as UTF-8, and "did you mean" for unknown keys.

#include "worlds/YamlSection.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace slungsim {
namespace {

YamlSection sectionOf(const std::string& yaml) {
  auto doc = std::make_shared<YamlDocument>();
  doc->file = "t.yaml";
  return YamlSection(YAML::Load(yaml), "", doc);
}

template <typename Read>
std::string errorOf(const std::string& yaml, Read read) {
  try {
    YamlSection s = sectionOf(yaml);
    read(s);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlSection, IntegersAreParsedAsIntegersWithTheirRange) {
  auto n = [](const std::string& text) {
    YamlSection s = sectionOf("n: " + text + "\n");
    return s.integer("n", 7, 0, 1000);
  };
  EXPECT_EQ(n("0"), 0);
  EXPECT_EQ(n("1000"), 1000);
  EXPECT_EQ(n("+12"), 12);
  EXPECT_EQ(sectionOf("x: 1\n").integer("n", 7, 0, 1000), 7);  // absent: the fallback
  for (const char* bad : {"1.5", "1e3", ".inf", "2147483648", "1e12", "1001", "-1", "0x10", "ten",
                          "99999999999999999999"}) {
    EXPECT_EQ(errorOf(std::string("n: ") + bad + "\n",
                      [](YamlSection& s) { s.integer("n", 0, 0, 1000); }),
              std::string("t.yaml:1:4: key 'n': expected a whole number in [0, 1000], got \"") +
                  bad + "\"")
        << bad;
  }
}

TEST(YamlSection, UnsignedIntegersTakeTheFull64BitRange) {
  EXPECT_EQ(sectionOf("seed: 18446744073709551615\n").unsignedInteger("seed", 1),
            std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(sectionOf("seed: 2147483648\n").unsignedInteger("seed", 1), 2147483648ull);
  EXPECT_EQ(sectionOf("seed: 3000000000\n").unsignedInteger("seed", 1), 3000000000ull);
  for (const char* bad : {"18446744073709551616", "-1", "1e19", ".inf", "1.0"}) {
    EXPECT_NE(errorOf(std::string("seed: ") + bad + "\n",
                      [](YamlSection& s) { s.unsignedInteger("seed", 1); })
                  .find("expected a whole number in [0, 18446744073709551615]"),
              std::string::npos)
        << bad;
  }
}

TEST(YamlSection, NumbersMustBeFiniteAndInsideTheirDomain) {
  auto read = [](YamlSection& s) { s.number("x", 1.0, NumberRule::positive()); };
  for (const char* bad : {".inf", "-.inf", ".nan", "inf", "1e308", "1000001", "0", "-1"}) {
    EXPECT_EQ(
        errorOf(std::string("x: ") + bad + "\n", read),
        std::string("t.yaml:1:4: key 'x': expected a number in (0, 1e+06], got \"") + bad + "\"")
        << bad;
  }
  NumberRule until = NumberRule::positive(10);
  until.allow_infinity = true;
  EXPECT_EQ(sectionOf("x: .inf\n").number("x", 1.0, until), INFINITY);
  EXPECT_EQ(errorOf("v: [1, .inf, 2]\n",
                    [](YamlSection& s) {
                      s.vector3("v", {0, 0, 0});
                    }),
            "t.yaml:1:4: key 'v': expected a list of 3 numbers [x, y, z], each a number in "
            "[-1e+06, 1e+06], got [\"1\", \".inf\", \"2\"]");
}

TEST(YamlSection, NullValuesAreErrorsNotDefaults) {
  EXPECT_EQ(errorOf("x:\ny: 2\n", [](YamlSection& s) { s.number("x", 5.0); }),
            "t.yaml:1:1: key 'x': expected a number in [-1e+06, 1e+06], got null (remove the key "
            "to use the default)");
  EXPECT_NE(errorOf("x: ~\n", [](YamlSection& s) { s.text("x", "d"); }).find("got null"),
            std::string::npos);
  EXPECT_NE(errorOf("x: null\n", [](YamlSection& s) { s.boolean("x", true); }).find("got null"),
            std::string::npos);
  EXPECT_EQ(errorOf("wind:\n", [](YamlSection& s) { s.section("wind"); }),
            "t.yaml:1:1: key 'wind': expected a mapping of keys, got null (remove the key to use "
            "the default)");
}

TEST(YamlSection, DuplicateKeysNameBothPlaces) {
  EXPECT_EQ(errorOf("a: 1\nb: 2\na: 3\n", [](YamlSection&) {}),
            "t.yaml:3:1: key 'a': duplicate key (first given at t.yaml:1:1); give each key once");
  EXPECT_EQ(
      errorOf("s: {k: 1, k: 2}\n", [](YamlSection& s) { s.section("s"); }),
      "t.yaml:1:11: key 's.k': duplicate key (first given at t.yaml:1:5); give each key once");
}

TEST(YamlSection, TextMustBeUtf8AndUnknownKeysGetASuggestion) {
  EXPECT_EQ(errorOf("name: \xff\n", [](YamlSection& s) { s.text("name", ""); }),
            "t.yaml:1:7: key 'name': expected valid UTF-8 text, got \"\\xff\"");
  EXPECT_EQ(sectionOf("name: \"Zürich\"\n").text("name", ""), "Zürich");
  EXPECT_EQ(errorOf("mass_kgg: 1\n",
                    [](YamlSection& s) {
                      s.number("mass_kg", 1.0);
                      s.finish();
                    }),
            "t.yaml:1:1: key 'mass_kgg': unknown key (see worlds/README.md for the schema); did "
            "you mean 'mass_kg'?");
}

}  // namespace
}  // namespace slungsim
