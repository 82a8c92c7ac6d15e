// Sweeps at cluster scale: a shard validates only its own runs, the run list is made run by run
// (memory independent of the run count), and `--output rows` keeps one append-only file per shard
// whose table is byte for byte the run folders' one, also after a torn last line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "cli/CliTestSupport.hpp"
#include "engine/Telemetry.hpp"
#include "studies/Experiment.hpp"
#include "studies/SweepResults.hpp"
#include "studies/SweepRunner.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::countLines;
using testing::readFile;
using testing::runCli;
using testing::runShell;
using testing::TempDir;

/// 8 short runs (2 rod lengths x 4 noise seeds): enough for shards, jobs and a torn row, fast.
constexpr const char* kRowsExperiment = R"(name: rows
base: abrupt-stop
set:
  duration_s: 1.5
  reference.start_s: 0
  reference.ramp_s: 1
  input_noise.thrust_variance_N2: 0.05
grid:
  payload.rod_length_m: [0.2, 0.4]
seeds: 4
)";

struct SweepScale : ::testing::Test {
  TempDir dir{"sweepscale"};
  std::string file = (dir.path / "rows.yaml").string();
  void SetUp() override { std::ofstream(file) << kRowsExperiment; }
  std::string out(const std::string& name) const { return (dir.path / name).string(); }
  std::size_t filesUnder(const std::string& d) const {
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(d)) n += e.is_regular_file() ? 1 : 0;
    return n;
  }
};

using Value = std::pair<std::string, std::string>;

Experiment load(const std::string& yaml) {
  return ExperimentLoader::loadString(yaml, "exp.yaml");
}

TEST(RunList, EveryRunMadeFromItsIndexIsTheOneOfTheWholeExpansion) {
  // grid x zip x random draws (more than one checkpoint block) x seeds, against an independent
  // expansion: the cartesian product written out as nested loops over the same draws.
  const Experiment e = load(
      "base: hover\ngrid:\n  a.x: [1, 2]\nzip:\n  - {b.y: [5, 6, 7], c.z: [8, 9, 10]}\n"
      "random: {count: 1500, seed: 3, keys: {u: {uniform: [0, 1]}, n: {normal: [0, 2]}}}\n"
      "seeds: [4, 9]\n");
  const RunList list(e);
  ASSERT_EQ(list.size(), 2u * 3u * 1500u * 2u);
  // the draws made in one sequence, as documented (53-bit uniforms, Box-Muller), across the
  // checkpoints of RunList::kDrawBlock draws
  std::mt19937_64 rng(3);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<std::pair<std::string, std::string>> draws;
  for (std::size_t j = 0; j < 1500; ++j) {
    const double u = unit();
    const double u1 = unit(), u2 = unit();
    const double n = 2.0 * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(6.283185307179586 * u2);
    draws.emplace_back(formatNumber(u), formatNumber(n));
  }
  std::size_t i = 0;
  for (const char* a : {"1", "2"}) {
    for (int z = 0; z < 3; ++z) {
      for (std::size_t j = 0; j < 1500; ++j) {
        for (std::uint64_t seed : {4u, 9u}) {
          if (i % 97 == 0 || j % 1024 < 2) {  // a sample, and both sides of every block edge
            const SweepRun r = list.at(i);
            ASSERT_EQ(r.values.size(), 5u);
            EXPECT_EQ(r.values[0].second, a);
            EXPECT_EQ(r.values[1].second, std::to_string(5 + z));
            EXPECT_EQ(r.values[2].second, std::to_string(8 + z));
            EXPECT_EQ(r.values[3], Value("u", draws[j].first));
            EXPECT_EQ(r.values[4], Value("n", draws[j].second));
            EXPECT_EQ(r.seed, seed);
          }
          ++i;
        }
      }
    }
  }
}

TEST(RunList, TheFirstRepeatedRunIsTheOneAFullScanOfTheIdsFinds) {
  // A choice of 3 values x 2 keys over 40 draws repeats; the full scan keeps the first run of
  // each id, exactly as validation did before it became one pass over the draws.
  const Experiment e = load(
      "base: hover\ngrid:\n  g: [1, 2]\nrandom:\n  count: 40\n  seed: 5\n  keys:\n"
      "    a: {choice: [x, y, z]}\n    b: {choice: [p, q, r]}\nseeds: 2\n");
  const std::vector<SweepRun> runs = expandRuns(e);
  std::map<std::string, std::size_t> first;
  std::optional<std::pair<std::size_t, std::size_t>> expected;
  for (const SweepRun& r : runs) {
    auto [it, fresh] = first.emplace(r.id, r.index);
    if (!fresh) {
      expected = std::pair{r.index, it->second};
      break;
    }
  }
  ASSERT_TRUE(expected.has_value());
  EXPECT_EQ(RunList(e).firstRepeatedRun(), expected);
  EXPECT_FALSE(RunList(load("base: hover\nrandom: {count: 50, keys: {u: {uniform: [0, 1]}}}\n"))
                   .firstRepeatedRun()
                   .has_value());
}

TEST(SweepManifestStream, ExperimentJsonWrittenRunByRunIsTheDomsBytes) {
  const Experiment e = load(
      "base: hover\ngrid:\n  a.x: [1, 2]\nrandom: {count: 3, keys: {u: {uniform: [0, 1]}}}\n"
      "seeds: 2\n");
  const SweepManifest whole = makeManifest(e, expandRuns(e));
  const RunList list(e);
  std::ostringstream json, csv;
  writeManifestJson(json, manifestHeader(list, experimentHash(list), SweepOutput::Runs), list);
  writeManifestCsv(csv, whole, list);
  EXPECT_EQ(json.str(), manifestJson(whole));
  EXPECT_EQ(csv.str(), manifestCsv(whole));
  EXPECT_EQ(experimentHash(list), whole.hash);
}

TEST(ShardValidation, AShardLoadsOnlyItsOwnRuns) {
  const Experiment e = load("base: hover\ngrid:\n  duration_s: [1, 2, 3, 4, 5, 6, 7]\n");
  const RunList list(e);
  std::vector<std::size_t> loaded;
  validateRuns(list, 1, 3, [&](std::size_t i) { loaded.push_back(i); });
  EXPECT_EQ(loaded, (std::vector<std::size_t>{1, 4}));
}

TEST_F(SweepScale, ABadValueFailsOnlyTheShardThatOwnsItsRun) {
  // run 1 (duration_s -1) belongs to shard 1 of 2; shard 0 has runs 0 and 2 and never loads it
  std::ofstream(file) << "name: bad\nbase: hover\ngrid:\n  duration_s: [1, -1, 2]\n";
  const auto own = runCli("sweep " + file + " --dry-run --shard 0/2");
  EXPECT_EQ(own.exit_code, 0) << own.output;
  const auto other = runCli("sweep " + file + " --dry-run --shard 1/2");
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("run 1 ("), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("rows.yaml:4:"), std::string::npos) << other.output;
  const auto real = runCli("sweep " + file + " --out " + out("bad") + " --shard 0/2");
  EXPECT_EQ(real.exit_code, 0) << real.output;
}

TEST_F(SweepScale, AMillionRunDryRunOfOneShardStaysSmallAndQuick) {
  if (runShell("command -v /usr/bin/time").exit_code != 0) {
    GTEST_SKIP() << "GNU time is not installed (scripts/setup.sh installs it)";
  }
  // 10^6 runs: holding them (as the run list did: ~300 B each) would take ~300 MB, and
  // validating all of them in every shard ~8 min; shard 0 of 10^4 loads 100 and hashes 10^6 ids.
  std::ofstream(file) << "name: big\nbase: hover\nset: {duration_s: 0.01}\nrandom:\n"
                         "  count: 1000000\n  keys:\n"
                         "    input_noise.thrust_variance_N2: {uniform: [0.001, 0.01]}\n";
  const std::string rss = out("rss.txt");
  // (SIGKILL: a dry run does not stop on SIGTERM; time reports the largest of its children)
  const auto r =
      runShell("/usr/bin/time -f %M -o " + rss + " timeout -s KILL 30 " + SLUNGSIM_CLI_PATH +
               " sweep " + file + " --dry-run --shard 0/10000 2>&1 | tail -n 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.substr(0, r.output.find(' ')), "990000") << r.output;  // the shard's last
  const double peak_mb = std::stod(readFile(rss)) / 1024.0;
  // The promise (README); measured ~25 MB. Not under ASan, whose shadow memory and quarantine
  // alone take ~500 MB of RSS (measured 571 MB); there the 30 s bound still fails a run list
  // held or validated whole.
  if (!testing::kSanitizerBuild) {
    EXPECT_LT(peak_mb, 100.0);
  }
}

TEST_F(SweepScale, RowsGiveTheRunFoldersTableByteForByteWithJobsAndShards) {
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("runs") + " --jobs 1").exit_code, 0);
  const std::string table = readFile(out("runs") + "/results.csv");
  ASSERT_EQ(countLines(table), 9);
  // --jobs 2 in one folder: experiment.json, the shard's rows, results.csv
  const auto j2 = runCli("sweep " + file + " --out " + out("rows") + " --jobs 2 --output rows");
  ASSERT_EQ(j2.exit_code, 0) << j2.output;
  EXPECT_EQ(readFile(out("rows") + "/results.csv"), table);
  EXPECT_EQ(filesUnder(out("rows")), 3u);
  EXPECT_EQ(countLines(readFile(out("rows") + "/rows-0-of-1.jsonl")), 8);
  // three shards in their own folders, then merge
  std::string dirs;
  for (const char* k : {"0", "1", "2"}) {
    const std::string d = out(std::string("s") + k);
    const auto r = runCli("sweep " + file + " --out " + d + " --output rows --shard " + k + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(d + "/results.csv"));
    dirs += " " + d;
  }
  const auto merged = runCli("sweep merge" + dirs + " --out " + out("merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(readFile(out("merged") + "/results.csv"), table);
  // two shards into one folder: the last one to finish writes the table
  for (const char* k : {"0", "1"}) {
    ASSERT_EQ(
        runCli("sweep " + file + " --out " + out("one") + " --output rows --shard " + k + "/2")
            .exit_code,
        0);
  }
  EXPECT_EQ(readFile(out("one") + "/results.csv"), table);
  // a folder of the other kind is refused, for a sweep and for a merge
  EXPECT_EQ(runCli("sweep " + file + " --out " + out("runs") + " --output rows").exit_code, 2);
  EXPECT_EQ(
      runCli("sweep merge " + out("runs") + " " + out("rows") + " --out " + out("x")).exit_code, 2);
}

TEST_F(SweepScale, AResumeAfterATornLastRowMakesThatRunAgainAndTheSameTable) {
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("ref") + " --output rows").exit_code, 0);
  const std::string rows = readFile(out("ref") + "/rows-0-of-1.jsonl");
  // GIVEN a shard killed while writing its fourth row: three whole rows, half of the fourth
  std::size_t third_end = 0;
  for (int i = 0; i < 3; ++i) third_end = rows.find('\n', third_end) + 1;
  const std::size_t fourth_end = rows.find('\n', third_end) + 1;
  const std::string d = out("killed");
  fs::create_directories(d);
  fs::copy_file(out("ref") + "/experiment.json", d + "/experiment.json");
  std::ofstream(d + "/rows-0-of-1.jsonl", std::ios::binary)
      << rows.substr(0, third_end + (fourth_end - third_end) / 2);
  // THEN merge ignores the torn line and misses that run and the four after it
  const auto early = runCli("sweep merge " + d);
  EXPECT_NE(early.exit_code, 0);
  EXPECT_NE(early.output.find("torn: "), std::string::npos) << early.output;
  EXPECT_NE(early.output.find("error: 5 runs are missing"), std::string::npos) << early.output;
  // WHEN resumed THEN the five runs are made, the torn bytes are gone, the table is the same
  const auto resumed = runCli("sweep " + file + " --out " + d + " --output rows --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ran 5, skipped 3 complete"), std::string::npos) << resumed.output;
  const std::string after = readFile(d + "/rows-0-of-1.jsonl");
  EXPECT_EQ(after.substr(0, third_end), rows.substr(0, third_end));
  EXPECT_EQ(countLines(after), 8);
  EXPECT_EQ(readFile(d + "/results.csv"), readFile(out("ref") + "/results.csv"));
  // AND a second resume has nothing left to do
  const auto again = runCli("sweep " + file + " --out " + d + " --output rows --resume");
  EXPECT_NE(again.output.find("ran 0, skipped 8 complete"), std::string::npos) << again.output;
}

TEST_F(SweepScale, ASlurmArrayOfRowsPassesTheOutputToEveryTask) {
  const auto r =
      runCli("sweep slurm " + file + " --out " + out("cluster") + " --tasks 4 --output rows");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string script = readFile(out("cluster") + "/sweep.sbatch");
  EXPECT_NE(script.find("/4\" --resume --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --output 'rows'\n"),
            std::string::npos)
      << script;
  ASSERT_EQ(runCli("sweep slurm " + file + " --out " + out("c2") + " --tasks 4").exit_code, 0);
  EXPECT_EQ(readFile(out("c2") + "/sweep.sbatch").find("--output 'rows'"), std::string::npos);
}

TEST_F(SweepScale, RowsRefuseAnExperimentThatKeepsTelemetry) {
  std::ofstream(file) << kRowsExperiment << "outputs: [summary, telemetry]\n";
  const auto r = runCli("sweep " + file + " --out " + out("t") + " --output rows");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--output runs"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out("t")));
}

}  // namespace
}  // namespace slungsim
