#include "studies/Experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "cli/CliTestSupport.hpp"
#include "studies/SmallExperiment.hpp"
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

TEST(Experiment, ValuesListedTwiceAreCaughtNumericallyWithBothPositions) {
  // 0.1, 0.10 and 1e-1 are one double: three identical runs, not three points
  EXPECT_EQ(errorOf("base: hover\ngrid:\n  a.x: [0.1, 0.10, 1e-1]\n"),
            "exp.yaml:3:14: key 'grid.a.x': value 0.10 is listed twice (as 0.1 at exp.yaml:3:9): "
            "the runs would be identical");
  EXPECT_NE(errorOf("base: hover\ngrid:\n  p: [[0, 0, 1], [0, 0.0, 1e0]]\n")
                .find("exp.yaml:3:18: key 'grid.p': value [0, 0.0, 1e0] is listed twice"),
            std::string::npos);
  EXPECT_NE(errorOf("base: hover\ngrid:\n  c: [pid, lqr, pid]\n")
                .find("exp.yaml:3:17: key 'grid.c': value pid is listed twice (as pid at "
                      "exp.yaml:3:7)"),
            std::string::npos);
  // zipped lists repeat only when every list of the group repeats at the same two positions
  EXPECT_EQ(errorOf("base: hover\nzip:\n  - {a: [1, 2, 1.0], b: [5, 6, 5]}\n"),
            "exp.yaml:3:16: key 'zip.a': entry 3 of the group repeats entry 1 (at exp.yaml:3:10) "
            "in every list: the runs would be identical");
  EXPECT_EQ(expandRuns(load("base: hover\nzip:\n  - {a: [1, 1], b: [5, 6]}\n")).size(), 2u);
  EXPECT_EQ(expandRuns(load("base: hover\ngrid:\n  a: [0.1, 0.11, -0.1]\n")).size(), 3u);
}

TEST(Experiment, DocumentAndBaseErrorsHaveTheirPosition) {
  EXPECT_EQ(errorOf("base: hover\n---\nbase: hover\n"),
            "exp.yaml:3:1: expected one YAML document, found 2 (the second starts here)");
  const std::string misspelt = errorOf("name: x\nbase: hoverr\n");
  EXPECT_EQ(misspelt.rfind("exp.yaml:2:7: key 'base': hoverr: no such file, and no shipped world "
                           "of that name",
                           0),
            0u)
      << misspelt;
  EXPECT_NE(misspelt.find("'hover'"), std::string::npos) << misspelt;  // did you mean
  // a scenario path is relative to the experiment file
  const testing::TempDir dir("experiment-base");
  std::ofstream(dir.path / "world.yaml") << "name: w\n";
  std::ofstream(dir.path / "ok.yaml") << "base: world.yaml\n";
  std::ofstream(dir.path / "missing.yaml") << "grid: {a: [1]}\nbase: sub/none.yaml\n";
  EXPECT_EQ(ExperimentLoader::loadFile((dir.path / "ok.yaml").string()).base_path,
            (dir.path / "world.yaml").string());
  try {
    ExperimentLoader::loadFile((dir.path / "missing.yaml").string());
    ADD_FAILURE() << "a missing base file loads";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path / "missing.yaml").string() +
                                         ":2:7: key 'base': no scenario file " +
                                         (dir.path / "sub/none.yaml").string() +
                                         " (a relative path is relative to the experiment file)");
  }
}

TEST(Experiment, RunIdsAreTheDocumentedHashPinnedByAnIndependentImplementation) {
  // The ids are a folder's names and a resumed or merged sweep's identity, so they must never
  // change between builds. The expected values come from this Python transcription of the
  // hash documented in Experiment.hpp (not from this code):
  //   def h(text):
  //     x = 0xcbf29ce484222325                        # 64-bit FNV-1a
  //     for b in text.encode(): x ^= b; x = (x * 0x100000001b3) % 2**64
  //     x ^= x >> 33; x = (x * 0xff51afd7ed558ccd) % 2**64   # MurmurHash3 fmix64
  //     x ^= x >> 33; x = (x * 0xc4ceb9fe1a85ec53) % 2**64; x ^= x >> 33
  //     return '%016x' % x
  // applied to "BASE\noverride\noverride..." of each run of the shared small experiment, and to
  // "BASE\nsummary\nid0\nid1..." for the experiment hash.
  EXPECT_EQ(stableHash(""), "efd01f60ba992926");
  EXPECT_EQ(stableHash("a"), "82a2a958a9bece5b");
  const Experiment e = load(testing::kSmallExperiment);
  const auto runs = expandRuns(e);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].id, "58a848f3e345d8bb");   // rod 0.2, k_alpha 0, seed 1
  EXPECT_EQ(runs[7].id, "a5d5556bb6df44ce");   // rod 0.4, k_alpha 0, seed 2
  EXPECT_EQ(runs[11].id, "b6793d1399a05bc1");  // rod 0.4, k_alpha 1, seed 3
  EXPECT_EQ(experimentHash(e, runs), "a4d4fa4d03019623");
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

TEST(Experiment, AFileWithABomInsideOrANulIsRefusedAtItsPosition) {
  // Through loadFile, as `slungsim sweep` reads it: the bytes reach worlds/YamlText.hpp intact
  // (a NUL byte made yaml-cpp 0.7 loop), and the message names file:line:col.
  const testing::TempDir dir("experiment-bytes");
  const std::string bom = (dir.path / "bom.yaml").string();
  const std::string nul = (dir.path / "nul.yaml").string();
  std::ofstream(bom, std::ios::binary) << "base: hover\nseeds: [1]\nname: a\xEF\xBB\xBF\n";
  const char kNul[] = "base: hover\n# a\0b\n";
  std::ofstream(nul, std::ios::binary) << std::string(kNul, sizeof kNul - 1);
  auto errorOfFile = [](const std::string& path) {
    try {
      ExperimentLoader::loadFile(path);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorOfFile(bom), bom +
                                  ":3:8: byte-order mark (U+FEFF) inside the file; only the "
                                  "first character may be one");
  const std::string nul_error = errorOfFile(nul);
  EXPECT_EQ(nul_error.rfind(nul + ":2:4: ", 0), 0u) << nul_error;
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

}  // namespace
}  // namespace slungsim
