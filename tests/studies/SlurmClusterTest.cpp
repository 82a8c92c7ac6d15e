// `slungsim sweep slurm` on a real Slurm: a throwaway one-node cluster (munged, slurmctld,
// slurmd, all in a temporary folder on free loopback ports) runs the generated array and merge
// jobs, and the merged table must be byte-identical to a local `--jobs 2` run. Skipped only when
// not root or when Slurm/munge are not installed (scripts/setup.sh installs them); a cluster
// that does not come up is a failure with the daemons' logs.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"
#include "studies/LocalSlurmCluster.hpp"
#include "studies/SlurmScript.hpp"
#include "studies/SmallExperiment.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::Cluster;
using testing::findTool;
using testing::finished;
using testing::jobStates;
using testing::joined;
using testing::readFile;
using testing::runCli;
using testing::runShell;
using testing::TempDir;

const char* const kExperiment = testing::kSmallExperiment;

const std::string kCli = SLUNGSIM_CLI_PATH;

std::string firstMatch(const std::string& text, const char* pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : std::string();
}

std::size_t count(const std::vector<std::string>& states, const std::string& state) {
  return static_cast<std::size_t>(std::count(states.begin(), states.end(), state));
}

struct SlurmCluster : ::testing::Test {
  TempDir dir{"slurm"};
  std::string file = (dir.path / "small.yaml").string();
  std::string reference;  ///< results.csv of the same experiment run here with --jobs 2
  std::unique_ptr<Cluster> cluster;

  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root (SlurmUser=root, munged with its own key)";
    for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "scontrol", "sinfo"}) {
      if (findTool(tool).empty()) {
        GTEST_SKIP() << tool << " is not installed (scripts/setup.sh installs slurm-wlm, munge)";
      }
    }
    std::ofstream(file) << kExperiment;
    const auto local = runCli("sweep " + file + " --out " + out("local") + " --jobs 2");
    ASSERT_EQ(local.exit_code, 0) << local.output;
    reference = readFile(out("local") + "/results.csv");
    fs::create_directories(dir.path / "cluster");
    fs::permissions(dir.path, fs::perms::others_exec, fs::perm_options::add);  // munged's socket
    cluster = std::make_unique<Cluster>(dir.path / "cluster");
    const std::string why = cluster->start();
    ASSERT_EQ(why, "") << "the cluster did not start: " << why;
  }
  void TearDown() override { cluster.reset(); }  // daemons stopped before the folder goes

  std::string out(const std::string& name) const { return (dir.path / name).string(); }

  /// `sweep slurm FILE --out D --tasks 3`; returns the submit command it prints.
  std::string writeScripts(const std::string& experiment, const std::string& d) {
    const auto r = runShell(kCli + " sweep slurm " + shellQuote(experiment) + " --out " +
                            shellQuote(d) + " --tasks 3");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output.substr(0, r.output.find('\n'));
  }

  /// Waits until every task of job `id` has ended; their states.
  std::vector<std::string> waitForJob(const std::string& id) {
    std::vector<std::string> states;
    const bool done = cluster->waitUntil(
        [&] {
          states = jobStates(id);
          return finished(states);
        },
        120s);
    EXPECT_TRUE(done) << "job " << id << " is still " << joined(states) << "\n" << cluster->logs();
    return states;
  }

  /// Every task log of array job `id` names its own shard K/3 and ran its 4 runs.
  void expectOwnShards(const std::string& d, const std::string& id, std::vector<int> tasks) {
    for (int k : tasks) {
      const std::string log = readFile(d + "/logs/" + id + "_" + std::to_string(k) + ".err");
      EXPECT_NE(log.find("shard " + std::to_string(k) + "/3,"), std::string::npos) << log;
      EXPECT_NE(log.find("ran 4,"), std::string::npos) << log;
    }
  }
};

// Also a regression: in a folder with a space, sbatch rejected the unquoted --output directive.
TEST_F(SlurmCluster, ArrayJobAndItsMergeJobGiveTheLocalTable) {
  const std::string d = out("swept runs");
  const std::string submit = writeScripts(file, d);
  ASSERT_NE(submit.find("sbatch"), std::string::npos) << submit;
  // the printed command as a user pastes it; the array job's id too
  const auto r = runShell("{ " + submit + " && echo \"array=$jid\"; } 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output << cluster->logs();
  const std::string merge_id = firstMatch(r.output, R"(Submitted batch job (\d+))");
  const std::string array_id = firstMatch(r.output, R"(array=(\d+))");
  ASSERT_FALSE(merge_id.empty() || array_id.empty()) << r.output;

  const auto merge = waitForJob(merge_id);
  const auto tasks = jobStates(array_id);
  EXPECT_EQ(count(tasks, "COMPLETED"), 3u) << joined(tasks) << cluster->logs();
  ASSERT_EQ(joined(merge), "COMPLETED ") << readFile(d + "/logs/merge_" + merge_id + ".err");
  expectOwnShards(d, array_id, {0, 1, 2});
  const std::string merged = readFile(d + "/logs/merge_" + merge_id + ".err");
  EXPECT_NE(merged.find("wrote " + d + "/results.csv"), std::string::npos) << merged;
  EXPECT_EQ(readFile(d + "/results.csv"), reference);
}

// Regression: the script took N from SLURM_ARRAY_TASK_COUNT, so rerunning failed tasks with
// `sbatch --array=0,2 sweep.sbatch` made task 0 run shard 0/2 and task 2 fail ("shard 2/2").
TEST_F(SlurmCluster, ResubmittedArrayTasksRunTheirOwnShards) {
  const std::string d = out("resubmitted");
  ASSERT_EQ(runCli("sweep " + file + " --out " + d + " --shard 1/3").exit_code, 0);
  writeScripts(file, d);
  const auto r =
      runShell("sbatch --parsable --array=0,2 " + shellQuote(d + "/sweep.sbatch") + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string id = firstMatch(r.output, R"((\d+))");
  const auto tasks = waitForJob(id);
  EXPECT_EQ(joined(tasks), "COMPLETED COMPLETED ") << cluster->logs();
  expectOwnShards(d, id, {0, 2});
  EXPECT_EQ(readFile(d + "/results.csv"), reference);  // the folder is complete now
}

// Regression: without --kill-on-invalid-dep the merge job of a failed array stayed pending
// (DependencyNeverSatisfied) forever.
TEST_F(SlurmCluster, AFailedArrayTaskCancelsTheMergeJob) {
  const std::string doomed = out("doomed.yaml");
  std::ofstream(doomed) << kExperiment;
  const std::string d = out("failing");
  const std::string submit = writeScripts(doomed, d);
  fs::remove(doomed);  // every array task now fails (exit 2)
  const auto r = runShell("{ " + submit + " && echo \"array=$jid\"; } 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto merge = waitForJob(firstMatch(r.output, R"(Submitted batch job (\d+))"));
  EXPECT_EQ(joined(merge), "CANCELLED ");
  const auto tasks = jobStates(firstMatch(r.output, R"(array=(\d+))"));
  EXPECT_EQ(count(tasks, "FAILED"), 3u) << joined(tasks);
  EXPECT_FALSE(fs::exists(d + "/results.csv"));
}

// The same regression without a cluster: task 2 of `sbatch --array=0,2` gets these variables.
TEST(SlurmScript, ATaskOfAResubmittedSubsetRunsItsOwnShard) {
  TempDir dir("slurm-script");
  const std::string file = (dir.path / "small.yaml").string();
  std::ofstream(file) << kExperiment;
  const std::string d = (dir.path / "out").string();
  ASSERT_EQ(runCli("sweep slurm " + file + " --out " + d + " --tasks 3").exit_code, 0);
  const auto task = runShell(
      "SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=2 "
      "SLURM_ARRAY_TASK_COUNT=2 bash " +
      d + "/sweep.sbatch 2>&1");
  EXPECT_EQ(task.exit_code, 0) << task.output;
  EXPECT_NE(task.output.find("shard 2/3,"), std::string::npos) << task.output;
  EXPECT_NE(task.output.find("ran 4,"), std::string::npos) << task.output;
  const auto outside = runShell("env -u SLURM_ARRAY_TASK_ID bash " + d + "/sweep.sbatch 2>&1");
  EXPECT_NE(outside.exit_code, 0);
  EXPECT_NE(outside.output.find("not a Slurm array task"), std::string::npos) << outside.output;
}

// Regression (without a cluster): sbatch cut `#SBATCH --output=/a b/...` at the space.
TEST(SlurmScript, LogPathsAreQuotedAndAQuoteInTheFolderIsRefused) {
  TempDir dir("slurm-quote");
  const std::string file = (dir.path / "small.yaml").string();
  std::ofstream(file) << kExperiment;
  const std::string d = (dir.path / "with space").string();
  ASSERT_EQ(runCli("sweep slurm " + file + " --out " + shellQuote(d) + " --tasks 3").exit_code, 0);
  const std::string script = readFile(d + "/sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --output=\"" + d + "/logs/%A_%a.out\"\n"), std::string::npos)
      << script;
  EXPECT_NE(readFile(d + "/merge.sbatch").find("#SBATCH --error=\"" + d + "/logs/merge_%j.err\""),
            std::string::npos);
  const std::string quoted = (dir.path / "a\"b").string();
  const auto r = runCli("sweep slurm " + file + " --out " + shellQuote(quoted) + " --tasks 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("double quote"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(quoted));
}

// Regression: `sweep slurm` wrote scripts into another experiment's folder, so every array task
// failed on the cluster ("already holds another experiment") after waiting in the queue.
TEST(SlurmScript, AFolderOfAnotherExperimentIsRefusedBeforeAnythingIsSubmitted) {
  TempDir dir("slurm-other");
  const std::string file = (dir.path / "small.yaml").string();
  std::ofstream(file) << kExperiment;
  std::ofstream(dir.path / "other.yaml") << "base: hover\nset: {duration_s: 1}\nseeds: 2\n";
  const std::string d = (dir.path / "out").string();
  ASSERT_EQ(runCli("sweep " + (dir.path / "other.yaml").string() + " --out " + d).exit_code, 0);
  const auto r = runCli("sweep slurm " + file + " --out " + d + " --tasks 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("already holds another experiment"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/sweep.sbatch"));
  EXPECT_FALSE(fs::exists(d + "/logs"));
  // the same experiment again is fine (scripts regenerated next to its runs)
  ASSERT_EQ(
      runCli("sweep slurm " + (dir.path / "other.yaml").string() + " --out " + d + " --tasks 2")
          .exit_code,
      0);
}

TEST(SlurmClusterStart, ADaemonPortTakenAfterItWasFoundFreeIsReplaced) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root (SlurmUser=root, munged with its own key)";
  for (const char* tool : {"munged", "slurmctld", "slurmd", "scontrol", "sinfo"}) {
    if (findTool(tool).empty()) GTEST_SKIP() << tool << " is not installed";
  }
  // GIVEN a port that another process listens on, handed out as the first "free" one (what
  // happens when it is bound between freeLoopbackPort() and the daemon's own bind)
  const int busy = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  ASSERT_EQ(::bind(busy, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(busy, 1), 0);
  ASSERT_EQ(::getsockname(busy, reinterpret_cast<sockaddr*>(&a), &len), 0);
  const int busy_port = ntohs(a.sin_port);
  TempDir dir("slurm-port");
  fs::create_directories(dir.path / "cluster");
  fs::permissions(dir.path, fs::perms::others_exec, fs::perm_options::add);  // munged's socket
  int handed_out = 0;
  auto cluster = std::make_unique<Cluster>(dir.path / "cluster");
  cluster->setPortSource(
      [&] { return handed_out++ == 0 ? busy_port : testing::freeLoopbackPort(); });
  // WHEN the cluster starts THEN slurmctld, unable to bind, is started again on other ports
  const std::string why = cluster->start();
  EXPECT_EQ(why, "") << why;
  EXPECT_EQ(cluster->bindRetries(), 1);
  const std::string conf = readFile(dir.path / "cluster" / "slurm.conf");
  EXPECT_EQ(conf.find("SlurmctldPort=" + std::to_string(busy_port) + "\n"), std::string::npos)
      << conf;
  cluster.reset();  // daemons stopped before the folder goes
  ::close(busy);
}

}  // namespace
}  // namespace slungsim
