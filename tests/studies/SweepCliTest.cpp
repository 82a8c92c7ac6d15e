// slungsim sweep as a user runs it: parallel, sharded, resumed and merged runs give one table.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/CliTestSupport.hpp"
#include "studies/Experiment.hpp"
#include "studies/SmallExperiment.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::runCli;
using testing::runShell;
using testing::TempDir;

const char* const kExperiment = testing::kSmallExperiment;

struct SweepCli : ::testing::Test {
  TempDir dir{"sweep"};
  std::string file = (dir.path / "small.yaml").string();
  void SetUp() override { std::ofstream(file) << kExperiment; }
  std::string out(const std::string& name) const { return (dir.path / name).string(); }
};

TEST_F(SweepCli, JobsAndShardsGiveByteIdenticalResults) {
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("j1") + " --jobs 1").exit_code, 0);
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("j2") + " --jobs 2").exit_code, 0);
  for (const char* k : {"0", "1", "2"}) {
    const std::string shard_dir = out(std::string("s") + k);
    const auto r = runCli("sweep " + file + " --out " + shard_dir + " --shard " + k + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(shard_dir + "/results.csv"));  // a part only
  }
  const auto merged = runCli("sweep merge " + out("s0") + " " + out("s1") + " " + out("s2") +
                             " --out " + out("merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const std::string table = readFile(out("j1") + "/results.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 13);  // header + 12 runs
  EXPECT_EQ(readFile(out("j2") + "/results.csv"), table);
  EXPECT_EQ(readFile(out("merged") + "/results.csv"), table);
  // the seeds and gains really differ between rows: not 12 copies of one run
  EXPECT_NE(table.find(",0.4,1,3,completed,"), std::string::npos) << table.substr(0, 400);
  std::set<std::string> peaks;
  std::istringstream rows(table);
  std::string row;
  std::getline(rows, row);
  while (std::getline(rows, row)) peaks.insert(row.substr(row.find(",completed,")));
  EXPECT_EQ(peaks.size(), 12u);
}

TEST_F(SweepCli, InterruptedSweepResumesToTheSameTable) {
  // With telemetry kept, a run's files are renamed into its folder under an exclusive flock of
  // that folder (engine/OutputFiles.hpp): holding the lock holds the sweep inside that run.
  std::ofstream(file) << kExperiment << "outputs: [summary, telemetry]\n";
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("ref") + " --jobs 2").exit_code, 0);
  const std::vector<SweepRun> runs = expandRuns(ExperimentLoader::loadFile(file));
  const fs::path d = out("stopped"), held = d / "runs" / runs[3].id;
  fs::create_directories(held);
  const int lock = ::open(held.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  ASSERT_EQ(::flock(lock, LOCK_EX), 0);
  const pid_t pid =
      testing::spawnCli({"sweep", file, "--out", d.string(), "--jobs", "1"}, out("stopped.err"));
  ASSERT_GT(pid, 0);
  // GIVEN the sweep inside run 3: its telemetry temporary is there, its commit waits for the lock
  const fs::path telemetry_tmp = held / ("telemetry.csv.tmp" + std::to_string(pid));
  const bool inside = testing::waitFor(
      held, [&] { return fs::exists(telemetry_tmp); }, std::chrono::minutes(2), pid);
  // (the telemetry writer starts its worker, blocking the spawning thread's signals for that
  // instant, before it creates the temporary: with the file there, every mask is final)
  // WHEN SIGINT is sent, and only then the lock released. With --jobs 1 one thread of the sweep
  // takes signals (checked: the telemetry writer's worker blocks them all), so that thread runs
  // the handler before it returns from flock(): the stop is requested before run 3 ends,
  // whatever the timing.
  std::size_t threads = 0;
  for (const auto& t : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    std::ifstream status(t.path() / "status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("SigBlk:", 0) != 0) continue;
      const unsigned long long blocked = std::stoull(line.substr(7), nullptr, 16);
      threads += (blocked & (1ull << (SIGINT - 1))) == 0 ? 1 : 0;  // SIGINT not blocked
    }
  }
  ::kill(pid, SIGINT);
  ::close(lock);
  const int code = testing::waitExitCode(pid);
  ASSERT_TRUE(inside) << readFile(out("stopped.err"));
  EXPECT_EQ(threads, 1u);
  // THEN the run in flight finished, no other started, none is half-written, no table is claimed
  EXPECT_EQ(code, 130) << readFile(out("stopped.err"));
  std::size_t after_stop = 0;
  for (const auto& run_dir : fs::directory_iterator(d / "runs")) {
    const bool summary = fs::exists(run_dir.path() / "summary.json");
    EXPECT_EQ(fs::exists(run_dir.path() / "telemetry.csv"), summary) << run_dir.path();
    for (const auto& f : fs::directory_iterator(run_dir.path())) {
      EXPECT_EQ(f.path().filename().string().find(".tmp"), std::string::npos) << f.path();
    }
    after_stop += summary ? 1 : 0;
  }
  EXPECT_TRUE(fs::exists(held / "summary.json"));
  EXPECT_EQ(after_stop, 4u);  // one job takes the runs in order: 0, 1, 2, then 3 (held)
  EXPECT_FALSE(fs::exists(d / "results.csv"));
  // WHEN resumed THEN the table equals the uninterrupted one, and finished runs were not redone
  const auto resumed = runCli("sweep " + file + " --out " + d.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ran 8, skipped 4 complete"), std::string::npos) << resumed.output;
  EXPECT_EQ(readFile(d / "results.csv"), readFile(out("ref") + "/results.csv"));
}

TEST_F(SweepCli, AMisspeltKeyFailsBeforeAnythingRunsAndNamesTheExperimentLine) {
  std::ofstream(file) << "base: hover\ngrid:\n  payload.rod_lenght_m: [0.2, 0.3]\n";
  const auto start = std::chrono::steady_clock::now();
  const auto r = runCli("sweep " + file + " --out " + out("bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("small.yaml:3:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("payload.rod_lenght_m"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out("bad")));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

TEST_F(SweepCli, BadValuesShardsAndMergesAreErrors) {
  std::ofstream(dir.path / "badvalue.yaml")
      << "base: hover\ngrid:\n  payload.rod_length_m: [0.2, fast]\n";
  const auto v = runCli("sweep " + (dir.path / "badvalue.yaml").string() + " --out " + out("v"));
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.output.find("run 1"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("fast"), std::string::npos) << v.output;
  EXPECT_FALSE(fs::exists(out("v")));

  const auto shard = runCli("sweep " + file + " --out " + out("x") + " --shard 3/2");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.output.find("shard 3/2 does not exist"), std::string::npos) << shard.output;
  EXPECT_FALSE(fs::exists(out("x")));
  EXPECT_EQ(runCli("sweep " + file + " --shard slurm --dry-run").exit_code, 2);  // no array job

  // Two different experiments never merge, and a shard alone is missing runs
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("a") + " --shard 0/2").exit_code, 0);
  std::ofstream(dir.path / "other.yaml") << "base: hover\nset: {duration_s: 1}\nseeds: 2\n";
  ASSERT_EQ(runCli("sweep " + (dir.path / "other.yaml").string() + " --out " + out("b")).exit_code,
            0);
  const auto mixed = runCli("sweep merge " + out("a") + " " + out("b") + " --out " + out("m"));
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.output.find("refusing to mix"), std::string::npos) << mixed.output;
  const auto partial = runCli("sweep merge " + out("a") + " --out " + out("m"));
  EXPECT_EQ(partial.exit_code, 1);
  EXPECT_NE(partial.output.find("6 runs are missing"), std::string::npos) << partial.output;
  EXPECT_FALSE(fs::exists(out("m") + "/results.csv"));
  // and a folder of one experiment refuses another
  const auto into = runCli("sweep " + (dir.path / "other.yaml").string() + " --out " + out("a"));
  EXPECT_EQ(into.exit_code, 2);
  EXPECT_NE(into.output.find("already holds another experiment"), std::string::npos);
}

/// Rewrites a summary.json with `edit` applied (key order kept, as a run writes it).
void editSummary(const fs::path& summary,
                 const std::function<void(nlohmann::ordered_json&)>& edit) {
  auto j = nlohmann::ordered_json::parse(readFile(summary));
  edit(j);
  std::ofstream(summary, std::ios::trunc) << j.dump(2);
}

/// The cells of one CSV line (no quoted fields in these tables).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

struct SweepTable : SweepCli {
  std::vector<SweepRun> runs;
  void SetUp() override {
    SweepCli::SetUp();
    runs = expandRuns(ExperimentLoader::loadFile(file));
    ASSERT_EQ(runCli("sweep " + file + " --out " + out("full") + " --jobs 2").exit_code, 0);
  }
  fs::path summary(int run) const {
    return out("full") + "/runs/" + runs[run].id + "/summary.json";
  }
};

TEST_F(SweepTable, AValueThatIsNotANumberIsAnErrorNamingFileKeyAndValueForMergeAndResume) {
  // GIVEN a summary whose metric is text, and another's stop field true
  editSummary(summary(5), [](auto& j) { j["metrics"]["alpha_peak_rad"] = "abc"; });
  const std::string expected = summary(5).string() +
                               ": key 'metrics.alpha_peak_rad': expected a number or null, got "
                               "\"abc\"";
  // WHEN merged THEN exit 2 naming file, key and value, and no table
  const auto merged = runCli("sweep merge " + out("full") + " --out " + out("m"));
  EXPECT_EQ(merged.exit_code, 2) << merged.output;
  EXPECT_NE(merged.output.find(expected), std::string::npos) << merged.output;
  EXPECT_FALSE(fs::exists(out("m") + "/results.csv"));
  // WHEN resumed THEN the same, before anything runs
  const std::string before = readFile(out("full") + "/results.csv");
  const auto resumed = runCli("sweep " + file + " --out " + out("full") + " --resume");
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_NE(resumed.output.find(expected), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("ran "), std::string::npos) << resumed.output;
  EXPECT_EQ(readFile(out("full") + "/results.csv"), before);
  // AND a nested field holding true is refused alike
  editSummary(summary(5), [](auto& j) { j["metrics"]["alpha_peak_rad"] = 0.25; });
  editSummary(summary(2),
              [](auto& j) { j["metrics"]["abrupt_stops"][0]["settling_time_s"] = true; });
  const auto stop = runCli("sweep merge " + out("full") + " --out " + out("m"));
  EXPECT_EQ(stop.exit_code, 2) << stop.output;
  EXPECT_NE(stop.output.find(summary(2).string() +
                             ": key 'metrics.abrupt_stops[0].settling_time_s': expected a number "
                             "or null, got true"),
            std::string::npos)
      << stop.output;
  editSummary(summary(2), [](auto& j) { j["metrics"]["abrupt_stops"][0]["settling_time_s"] = 1; });
  // AND a number beyond a double does not even parse: the file is corrupt, never an "inf" cell
  std::string text = readFile(summary(2));
  const auto at = text.find("\"alpha_rms_rad\": ") + 17;
  text.replace(at, text.find(',', at) - at, "1e999");
  std::ofstream(summary(2), std::ios::trunc) << text;
  const auto huge = runCli("sweep merge " + out("full") + " --out " + out("m"));
  EXPECT_EQ(huge.exit_code, 1) << huge.output;
  EXPECT_NE(huge.output.find("corrupt: " + summary(2).string() + ": " +
                             "[json.exception.out_of_range.406] number overflow parsing '1e999'"),
            std::string::npos)
      << huge.output;
  EXPECT_FALSE(fs::exists(out("m") + "/results.csv"));
}

TEST_F(SweepTable, AMetricThatNeverHappenedIsNullInTheSummaryAndAnEmptyCell) {
  editSummary(summary(0), [](auto& j) { j["metrics"]["alpha_peak_rad"] = nullptr; });
  const auto merged = runCli("sweep merge " + out("full") + " --out " + out("m"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  std::istringstream table(readFile(out("m") + "/results.csv"));
  std::string header, row0, row1;
  std::getline(table, header);
  std::getline(table, row0);
  std::getline(table, row1);
  const auto names = cells(header);
  const auto column = std::find(names.begin(), names.end(), "alpha_peak_rad") - names.begin();
  ASSERT_LT(column, static_cast<long>(names.size()));
  ASSERT_EQ(cells(row0).size(), names.size());
  EXPECT_EQ(cells(row0)[column], "");
  EXPECT_NE(cells(row1)[column], "") << row1;  // only run 0 has none
}

TEST_F(SweepTable, ACorruptSummaryIsReportedAsCorruptNotMissingAndResumeRunsItAgain) {
  const std::string reference = readFile(out("full") + "/results.csv");
  const std::string whole = readFile(summary(4));
  std::ofstream(summary(4), std::ios::trunc) << whole.substr(0, whole.size() / 2);
  // WHEN merged THEN the file is named as corrupt with the JSON error, not counted as missing
  const auto merged = runCli("sweep merge " + out("full") + " --out " + out("m"));
  EXPECT_EQ(merged.exit_code, 1) << merged.output;
  EXPECT_NE(merged.output.find("corrupt: " + summary(4).string() + ": [json.exception.parse_error"),
            std::string::npos)
      << merged.output;
  EXPECT_NE(merged.output.find("1 runs have only corrupt summaries"), std::string::npos)
      << merged.output;
  EXPECT_EQ(merged.output.find("runs are missing"), std::string::npos) << merged.output;
  EXPECT_FALSE(fs::exists(out("m") + "/results.csv"));
  // WHEN resumed THEN that run is made again (and said so), and the table is the reference
  const auto resumed = runCli("sweep " + file + " --out " + out("full") + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(
      resumed.output.find("corrupt: " + summary(4).string() + ": [json.exception.parse_error"),
      std::string::npos)
      << resumed.output;
  EXPECT_NE(resumed.output.find("ran 1, skipped 11 complete"), std::string::npos) << resumed.output;
  EXPECT_EQ(readFile(out("full") + "/results.csv"), reference);
}

TEST_F(SweepTable, MergeListsTheRunsCompleteInMoreThanOneFolder) {
  // GIVEN shard 0 of 2 in its own folder, next to the whole sweep
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("half") + " --shard 0/2").exit_code, 0);
  // WHEN both are merged THEN each of shard 0's runs (even indices) is listed once as duplicated
  const auto merged =
      runCli("sweep merge " + out("half") + " " + out("full") + " --out " + out("m"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  for (const SweepRun& r : runs) {
    const std::string line = "duplicated: run " + r.id + " is complete in more than one folder";
    const auto first = merged.output.find(line);
    EXPECT_EQ(first != std::string::npos, r.index % 2 == 0) << r.index << "\n" << merged.output;
    if (first != std::string::npos) {
      EXPECT_EQ(merged.output.find(line, first + 1), std::string::npos) << merged.output;
    }
  }
  EXPECT_EQ(readFile(out("m") + "/results.csv"), readFile(out("full") + "/results.csv"));
  // AND one folder named twice is one copy, not a duplicate
  const auto twice =
      runCli("sweep merge " + out("full") + " " + out("full") + "/ --out " + out("n"));
  ASSERT_EQ(twice.exit_code, 0) << twice.output;
  EXPECT_EQ(twice.output.find("duplicated"), std::string::npos) << twice.output;
}

TEST_F(SweepCli, AShardPrintsTheMergeCommandAndTheMergedFolderHoldsEveryRun) {
  std::ofstream(file) << kExperiment << "outputs: [summary, telemetry]\n";
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("ref") + " --jobs 2").exit_code, 0);
  // GIVEN three shards, each in its own folder s0, s1, s2
  std::string hint;
  for (const char* k : {"0", "1", "2"}) {
    const auto r =
        runCli("sweep " + file + " --out " + out(std::string("s") + k) + " --shard " + k + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    if (std::string(k) == "1") hint = r.output;
  }
  // THEN shard 1 printed the command that merges all three folders
  const std::string command =
      "slungsim sweep merge " + out("s0") + " " + out("s1") + " " + out("s2") + "\n";
  const auto at = hint.find(command);
  ASSERT_NE(at, std::string::npos) << hint;
  EXPECT_NE(hint.find("4 of the 12 runs are in " + out("s1")), std::string::npos) << hint;
  // WHEN that command is run THEN its folder holds the table and every run, whole
  const auto merged = runShell(std::string(SLUNGSIM_CLI_PATH) +
                               command.substr(std::string("slungsim").size()) + " 2>&1");
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(readFile(out("s0") + "/results.csv"), readFile(out("ref") + "/results.csv"));
  const std::vector<SweepRun> runs = expandRuns(ExperimentLoader::loadFile(file));
  for (const SweepRun& r : runs) {  // the shard's own files (a summary holds its wall time)
    const std::string own = out("s" + std::to_string(r.index % 3)) + "/runs/" + r.id + "/";
    for (const char* f : {"summary.json", "telemetry.csv"}) {
      EXPECT_EQ(readFile(out("s0") + "/runs/" + r.id + "/" + f), readFile(own + f))
          << r.index << " " << f;
    }
    EXPECT_EQ(readFile(own + "telemetry.csv"),
              readFile(out("ref") + "/runs/" + r.id + "/telemetry.csv"));
  }
  // AND a run of another shard renders from the merged folder
  const std::string run_dir = out("s0") + "/runs/" + runs[1].id;
  const auto render = runCli("render --from " + run_dir + " --out " + out("frames") +
                             " --frames --no-video --width 64 --height 36 --no-hud --fps 5");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  EXPECT_TRUE(fs::exists(out("frames") + "/frames/" + testing::frameName(0)));
  // AND a merge again (links already there) changes nothing
  const auto again = runShell(std::string(SLUNGSIM_CLI_PATH) +
                              command.substr(std::string("slungsim").size()) + " 2>&1");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("duplicated"), std::string::npos) << again.output;  // same files
  EXPECT_EQ(readFile(out("s0") + "/results.csv"), readFile(out("ref") + "/results.csv"));
}

TEST_F(SweepCli, ARowsRecordedOverridesReproduceItsSummary) {
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("p") + " --jobs 2").exit_code, 0);
  const auto manifest = nlohmann::json::parse(readFile(out("p") + "/experiment.json"));
  const std::string id = manifest["runs"][7]["id"];
  const auto summary = nlohmann::json::parse(readFile(out("p") + "/runs/" + id + "/summary.json"));
  // provenance: the overrides are recorded; re-running them as a plain `run` gives the same
  std::string sets;
  for (const auto& o : summary["overrides"]) sets += " --set '" + o.get<std::string>() + "'";
  const auto again = runCli("run abrupt-stop" + sets + " --out " + out("again"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto rerun = nlohmann::json::parse(readFile(out("again") + "/summary.json"));
  EXPECT_EQ(rerun["metrics"], summary["metrics"]);
  EXPECT_EQ(rerun["seed"], summary["seed"]);
  EXPECT_EQ(summary["labels"]["run_id"], id);
}

TEST_F(SweepCli, SlurmScriptIsWrittenWithOneTaskPerShard) {
  const auto r = runCli("sweep slurm " + file + " --out " + out("cluster") +
                        " --tasks 4 --partition debug --time 00:10:00 --cpus-per-task 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string script = readFile(out("cluster") + "/sweep.sbatch");
  for (const char* line :
       {"#SBATCH --array=0-3", "#SBATCH --partition=debug", "#SBATCH --time=00:10:00",
        "#SBATCH --cpus-per-task=2", "%A_%a",
        "--shard \"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}/4\" --resume"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
  }
  const std::string merge = readFile(out("cluster") + "/merge.sbatch");
  EXPECT_NE(merge.find("sweep merge"), std::string::npos) << merge;
  EXPECT_NE(merge.find("#SBATCH --kill-on-invalid-dep=yes"), std::string::npos) << merge;
  EXPECT_NE(r.output.find("sbatch --dependency=afterok:"), std::string::npos) << r.output;
  EXPECT_EQ(runCli("sweep slurm " + file + " --out " + out("c2") + " --tasks 0").exit_code, 2);
  EXPECT_EQ(
      runCli("sweep slurm " + file + " --out " + out("c3") + " --tasks 2 --time soon").exit_code,
      2);
}

}  // namespace
}  // namespace slungsim
