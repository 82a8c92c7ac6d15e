// slungsim sweep as a user runs it: parallel, sharded, resumed and merged runs give one table.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/CliTestSupport.hpp"
#include "studies/SmallExperiment.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::runCli;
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
  ASSERT_EQ(runCli("sweep " + file + " --out " + out("ref") + " --jobs 2").exit_code, 0);
  // GIVEN a sweep stopped by SIGINT after its first completed run
  const fs::path d = out("stopped");
  fs::create_directories(d / "runs");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 2);
    execl(SLUNGSIM_CLI_PATH, SLUNGSIM_CLI_PATH, "sweep", file.c_str(), "--out", d.c_str(), "--jobs",
          "1", nullptr);
    _exit(127);
  }
  auto completedRuns = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d / "runs", ec)) {
      n += fs::exists(e.path() / "summary.json") ? 1 : 0;
    }
    return n;
  };
  const bool started = testing::waitFor(
      d / "runs", [&] { return completedRuns() >= 1; }, std::chrono::minutes(5), pid);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(started);
  ASSERT_TRUE(WIFEXITED(status));
  const int after_stop = completedRuns();
  if (WEXITSTATUS(status) == 130) {
    // THEN the runs in flight finished, none is half-written, and no table was claimed
    EXPECT_LT(after_stop, 12);
    EXPECT_FALSE(fs::exists(d / "results.csv"));
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0);  // it finished before the signal landed
  }
  // WHEN resumed THEN the table equals the uninterrupted one, and finished runs were not redone
  const auto resumed = runCli("sweep " + file + " --out " + d.string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("skipped " + std::to_string(after_stop) + " complete"),
            std::string::npos)
      << resumed.output;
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
