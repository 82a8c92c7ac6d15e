#include "studies/Experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/BoundedRun.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/YamlText.hpp"

namespace slungsim {
namespace {

Experiment load(const std::string& yaml) {
  return ExperimentLoader::loadString(yaml, "exp.yaml");
}

/// The message of the ScenarioError that loading `yaml` throws ("" if it loads).
std::string errorOf(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, GridIsTheCartesianProductWithTheLastKeyFastest) {
  const auto runs = expandRuns(load("base: hover\ngrid:\n  a.x: [1, 2, 3]\n  b.y: [10, 20]\n"));
  ASSERT_EQ(runs.size(), 6u);
  const std::vector<std::pair<std::string, std::string>> expected[] = {
      {{"a.x", "1"}, {"b.y", "10"}}, {{"a.x", "1"}, {"b.y", "20"}}, {{"a.x", "2"}, {"b.y", "10"}},
      {{"a.x", "2"}, {"b.y", "20"}}, {{"a.x", "3"}, {"b.y", "10"}}, {{"a.x", "3"}, {"b.y", "20"}}};
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].index, i);
    EXPECT_EQ(runs[i].values, expected[i]) << i;
    EXPECT_EQ(runs[i].overrides.size(), 2u);
  }
}

TEST(Experiment, ZipAdvancesTogetherAndSeedsReplicateEveryPoint) {
  const auto e = load(
      "base: hover\nset: {duration_s: 2}\nzip:\n  - {p.cda: [0.1, 0.2], p.d: [0.5, 0.7]}\n"
      "seeds: 3\n");
  const auto runs = expandRuns(e);
  ASSERT_EQ(runs.size(), 6u);  // 2 zipped points x 3 seeds
  EXPECT_EQ(runs[0].overrides,
            (std::vector<std::string>{"duration_s=2", "p.cda=0.1", "p.d=0.5", "seed=1"}));
  EXPECT_EQ(runs[5].overrides,
            (std::vector<std::string>{"duration_s=2", "p.cda=0.2", "p.d=0.7", "seed=3"}));
  std::set<std::string> ids;
  for (const auto& r : runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), runs.size());  // every run its own id
  EXPECT_EQ(runs[0].id.size(), 16u);
}

TEST(Experiment, RandomDrawsAreReproducibleInTheirBoundsAndCommonToGridPoints) {
  const std::string yaml =
      "base: hover\ngrid: {k: [0, 1]}\nrandom:\n  count: 400\n  seed: 9\n  keys:\n"
      "    u: {uniform: [2, 8]}\n    l: {log_uniform: [0.1, 10]}\n    n: {normal: [5, 2]}\n"
      "    c: {choice: [a, b, c]}\n";
  const auto a = expandRuns(load(yaml)), b = expandRuns(load(yaml));
  ASSERT_EQ(a.size(), 800u);
  double sum_n = 0.0, sum_n2 = 0.0, log_below_1 = 0;
  std::set<std::string> choices;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values);  // same seed, same draws
    const double u = std::stod(a[i].values[1].second), l = std::stod(a[i].values[2].second);
    const double n = std::stod(a[i].values[3].second);
    EXPECT_GE(u, 2.0);
    EXPECT_LT(u, 8.0);
    EXPECT_GE(l, 0.1);
    EXPECT_LT(l, 10.0);
    log_below_1 += l < 1.0 ? 1 : 0;
    sum_n += n;
    sum_n2 += n * n;
    choices.insert(a[i].values[4].second);
  }
  // grid point k=1 sees the same 400 draws as k=0 (common random numbers)
  for (size_t i = 0; i < 400; ++i) {
    EXPECT_EQ(a[i].values[1], a[i + 400].values[1]);
  }
  const double mean = sum_n / 800, sd = std::sqrt(sum_n2 / 800 - mean * mean);
  EXPECT_NEAR(mean, 5.0, 0.3);  // 400 distinct draws: standard error 0.1
  EXPECT_NEAR(sd, 2.0, 0.25);
  EXPECT_NEAR(log_below_1 / 800, 0.5, 0.08);  // log-uniform: half the draws below sqrt(0.1*10)
  EXPECT_EQ(choices, (std::set<std::string>{"a", "b", "c"}));
  // another seed, other draws
  const auto c =
      expandRuns(load("base: hover\nrandom: {count: 3, seed: 10, keys: {u: {uniform: [2, 8]}}}\n"));
  EXPECT_NE(c[0].values, a[0].values);
}

TEST(Experiment, ListValuesBecomeFlowYamlForTheSet) {
  const auto runs =
      expandRuns(load("base: hover\ngrid:\n  initial.position_m: [[0, 0, 1], [1, 2, 3]]\n"));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].overrides[0], "initial.position_m=[1, 2, 3]");
}

TEST(Experiment, BadInputIsRejectedWithItsPosition) {
  const std::pair<const char*, const char*> cases[] = {
      {"base: hover\ngrdi: {a: [1]}\n", "exp.yaml:2:1: key 'grdi': unknown key"},
      {"base: hover\ngrid: {}\n", "exp.yaml:2:7: key 'grid': an empty grid"},
      {"base: hover\ngrid:\n  a.x: []\n",
       "exp.yaml:3:8: key 'grid.a.x': expected a non-empty list"},
      {"base: hover\ngrid:\n  a.x: 3\n", "exp.yaml:3:8: key 'grid.a.x': expected a non-empty list"},
      {"base: hover\nzip:\n  - {a: [1, 2], b: [1]}\n",
       "exp.yaml:3:20: key 'zip.b': has 1 values but 'a' in the same group has 2"},
      {"base: hover\ngrid: {a: [1]}\nset: {a: 2}\n",
       "exp.yaml:3:7: key 'set.a': key 'a' is already"},
      {"base: hover\ngrid:\n  a: [1]\n  a: [2]\n", "exp.yaml:4:3: key 'grid.a': duplicate key"},
      {"base: hover\ngrid: {seed: [1, 2]}\n", "key 'grid.seed': sweep seeds with"},
      {"base: hover\nseeds: 0\n", "exp.yaml:2:8: key 'seeds': expected a count >= 1"},
      {"base: hover\nseeds: [1, -2]\n", "exp.yaml:2:12: key 'seeds': expected a whole number"},
      {"base: hover\nrandom: {count: 5, keys: {u: {uniform: [3, 1]}}}\n",
       "key 'random.keys.u.uniform': expected [a, b] with a < b"},
      {"base: hover\nrandom: {count: 5, keys: {u: {gauss: [3, 1]}}}\n",
       "key 'random.keys.u': unknown distribution 'gauss'"},
      {"base: hover\nrandom: {keys: {u: {uniform: [1, 3]}}}\n", "key 'random': needs 'count'"},
      {"base: hover\noutputs: [summary, video]\n", "key 'outputs': expected summary or telemetry"},
      {"grid: {a: [1]}\n", "key 'base': needs 'base'"},
      {"base: hover\n---\nbase: hover\n", "exp.yaml:3:1: expected one YAML document, found 2"},
      {"- base\n", "expected a mapping at the top level"},
      {"base: hover\n# \x01\n", "exp.yaml:2:3: control character"},
      {"base: hover\ngrid: {a: [1, 2]}\nseeds: 1000000\nrandom: {count: 100, keys: {u: {uniform: "
       "[0, 1]}}}\n",
       "more than 10000000 runs"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string message = errorOf(yaml);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "input:\n"
        << yaml << "message: " << message << "\nexpected: " << expected;
  }
}

TEST(Experiment, TextGoesThroughTheScenarioLoadersHardenedEntryPoint) {
  // worlds/YamlText.hpp: the checks scenario files get, including the byte-order mark the
  // experiment loader's own copy of them used to miss, and the limits.
  EXPECT_EQ(errorOf("base: hover\nname: \xEF\xBB\xBF\n"),
            "exp.yaml:2:7: byte-order mark (U+FEFF) inside the file; only the first character may "
            "be one");
  EXPECT_EQ(errorOf("base: hover\nname: !x a\n"),
            "exp.yaml:2:7: YAML tags ('!') are not used in experiment files");
  EXPECT_EQ(errorOf("\xEF\xBB\xBF"
                    "base: hover\n"),
            "");
  std::string wide = "base: hover\nseeds: [";
  for (std::size_t i = 0; i < YamlText::kMaxNodes; ++i) wide += "1, ";
  EXPECT_NE(errorOf(wide + "1]\n").find("YAML nodes; experiment files are smaller"),
            std::string::npos);
}

TEST(Experiment, ACommaAfterTheTopLevelNodeIsRejectedAtOnce) {
  // yaml-cpp 0.7 alone allocates until the process dies on this JSON with a trailing comma; in a
  // child under hard limits (512 MB, 5 s of CPU) so that a regression fails instead.
  const std::string json = "{\"base\": \"hover\", \"seeds\": [1, 2]},";
  const testing::BoundedRun run = testing::runBounded([&] { return errorOf(json + "\n"); });
  ASSERT_TRUE(run.finished) << "killed by a limit after " << run.elapsed_s << " s";
  EXPECT_LT(run.elapsed_s, 1.0);  // the bound; the rejection takes microseconds
  EXPECT_EQ(run.output.rfind(
                "exp.yaml:1:" + std::to_string(json.rfind(',') + 1) + ": YAML syntax error: ", 0),
            0u)
      << run.output;
}

TEST(Experiment, StableHashIsFixedAcrossBuilds) {
  // FNV-1a 64 of "" is cbf29ce484222325; with the MurmurHash3 finaliser applied by hand:
  // h ^= h>>33; h *= 0xff51afd7ed558ccd; h ^= h>>33; h *= 0xc4ceb9fe1a85ec53; h ^= h>>33.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  char expected[17];
  std::snprintf(expected, sizeof(expected), "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(stableHash(""), expected);
  EXPECT_NE(stableHash("a"), stableHash("b"));
}

}  // namespace
}  // namespace slungsim
