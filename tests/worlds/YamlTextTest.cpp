// YamlText: every YAML text (scenario file, --set value) is rejected, positioned, within 1 s and
// far below 512 MB, whatever it holds. The inputs are the one-character typos on which yaml-cpp
// 0.7 alone allocates until the process dies (issue 17, item 3); each runs in a forked child
// under hard limits (tests/support/BoundedRun.hpp), so a regression fails here instead of
// exhausting the machine.

#include "worlds/YamlText.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/BoundedRun.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/ScenarioLoader.hpp"

namespace slungsim {
namespace {

using testing::BoundedRun;
using testing::runBounded;

/// The loader's message for `yaml` with `sets`, computed in a bounded child.
BoundedRun loadBounded(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  return runBounded([&] {
    try {
      ScenarioLoader::loadString(yaml, "t.yaml", sets);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  });
}

/// 1-based column of the last ',' in a one-line text: where each trigger's error must point.
std::string commaColumn(const std::string& text) {
  return std::to_string(text.rfind(',') + 1);
}

// A rejection needs milliseconds; 1 s is the bound and leaves a loaded 2-core machine
// two orders of magnitude of slack. The old code never finished (killed by the 5 s CPU limit or
// std::bad_alloc at 512 MB).
constexpr double kRejectWithin_s = 1.0;

TEST(YamlText, ACommaAfterACompleteTopLevelNodeIsAPositionedSyntaxError) {
  for (const std::string text :
       {"&a,", "[a],", "\"a\",", "... ,", "--- &a,", "{\"name\": \"x\", \"duration_s\": 1},"}) {
    const BoundedRun run = loadBounded(text + "\n");
    ASSERT_TRUE(run.finished) << text << ": killed by a limit after " << run.elapsed_s << " s";
    EXPECT_LT(run.elapsed_s, kRejectWithin_s) << text;
    EXPECT_EQ(run.output.rfind("t.yaml:1:" + commaColumn(text) + ": YAML syntax error: ", 0), 0u)
        << text << " -> " << run.output;
    EXPECT_NE(run.output.find("at ','"), std::string::npos) << run.output;
  }
}

TEST(YamlText, ACommaAfterACompleteSetValueIsAPositionedError) {
  const std::string yaml = "name: a\nduration_s: 1\n";
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"initial.position_m", "[3,0,0],"}, {"name", "\"x\","}, {"name", "&a,"}}) {
    const std::string set = key + "=" + value;
    const BoundedRun run = loadBounded(yaml, {set});
    ASSERT_TRUE(run.finished) << set << ": killed by a limit after " << run.elapsed_s << " s";
    EXPECT_LT(run.elapsed_s, kRejectWithin_s) << set;
    const std::string prefix = "--set " + set + ": key '" + key + "': value is not valid YAML: ";
    EXPECT_EQ(run.output.rfind(prefix, 0), 0u) << run.output;
    EXPECT_NE(run.output.find("at ',' (at 1:" + commaColumn(value) + " of the value)"),
              std::string::npos)
        << run.output;
  }
}

TEST(YamlText, ACommaInsideFlowCollectionsAndPlainTextStaysValid) {
  // The same byte where YAML allows it: not an error, and the values are the file's.
  const Scenario s = ScenarioLoader::loadString(
      "name: a, b\ndescription: x,\ninitial:\n  position_m: [1\n  , 2, 3]\n", "t.yaml",
      {"initial.velocity_m_s=[4, 5, 6]", "description=\"y,\""});
  EXPECT_EQ(s.name, "a, b");
  EXPECT_EQ(s.description, "y,");
  EXPECT_EQ(s.setup.vehicles[0].initial.p_W_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.setup.vehicles[0].initial.v_W_m_s, Eigen::Vector3d(4, 5, 6));
}

TEST(YamlText, NestingNodeCountAndSizeAreBounded) {
  // Each limit is checked while libfyaml streams events, before yaml-cpp builds anything.
  const std::string deep = "a: " + std::string(YamlText::kMaxDepth, '[') + "1" +
                           std::string(YamlText::kMaxDepth, ']') + "\n";
  const BoundedRun nested = loadBounded(deep);
  ASSERT_TRUE(nested.finished);
  // the mapping is level 1, so the kMaxDepth-th '[' (0-based column 3 + kMaxDepth - 1) is too deep
  EXPECT_EQ(nested.output, "t.yaml:1:" + std::to_string(3 + YamlText::kMaxDepth) +
                               ": lists and mappings nested deeper than " +
                               std::to_string(YamlText::kMaxDepth) + " levels");

  std::string many = "a: [";
  for (std::size_t i = 0; i < YamlText::kMaxNodes; ++i) many += "1,";
  many += "1]\n";
  const BoundedRun wide = loadBounded(many);
  ASSERT_TRUE(wide.finished);
  EXPECT_LT(wide.elapsed_s, kRejectWithin_s);
  // nodes: the mapping, the key "a", the list, then the scalars; node kMaxNodes + 1 is the
  // (kMaxNodes - 2)-th scalar, at 0-based column 4 + 2 * (kMaxNodes - 3)
  EXPECT_EQ(wide.output, "t.yaml:1:" + std::to_string(4 + 2 * (YamlText::kMaxNodes - 3) + 1) +
                             ": more than " + std::to_string(YamlText::kMaxNodes) +
                             " YAML nodes; scenario files are smaller");

  const std::string big = "description: \"" + std::string(YamlText::kMaxBytes, 'x') + "\"\n";
  const BoundedRun large = loadBounded(big);
  ASSERT_TRUE(large.finished);
  EXPECT_EQ(large.output, "t.yaml:1:" + std::to_string(YamlText::kMaxBytes + 1) +
                              ": the file is longer than " + std::to_string(YamlText::kMaxBytes) +
                              " bytes (" + std::to_string(big.size()) +
                              "); scenario files are smaller");
}

TEST(YamlText, EveryShippedWorldIsOneDocumentWithinTheLimits) {
  // libfyaml must accept what yaml-cpp accepted before: every shipped world loads (the pinned
  // telemetry tests check that they still fly the same).
  for (const std::string& path : ScenarioLoader::shippedWorlds()) {
    EXPECT_NO_THROW(ScenarioLoader::loadFile(path, {})) << path;
  }
}

}  // namespace
}  // namespace slungsim
