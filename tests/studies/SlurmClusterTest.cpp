// `slungsim sweep slurm` on a real Slurm: a throwaway one-node cluster (munged, slurmctld,
// slurmd, all in a temporary folder on free loopback ports) runs the generated array and merge
// jobs, and the merged table must be byte-identical to a local `--jobs 2` run. Skipped only when
// not root or when Slurm/munge are not installed (scripts/setup.sh installs them); a cluster
// that does not come up is a failure with the daemons' logs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <thread>
#include <vector>

#include "cli/CliTestSupport.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::CliResult;
using testing::readFile;
using testing::runCli;
using testing::TempDir;

/// 12 short runs (2 x 2 grid x 3 noise seeds), as in SweepCliTest.
const char* kExperiment = R"(name: small
base: abrupt-stop
set:
  duration_s: 5
  reference.start_s: 0
  reference.ramp_s: 2
  input_noise.thrust_variance_N2: 0.05
grid:
  payload.rod_length_m: [0.2, 0.4]
  controller.gains.k_alpha_m_s_rad: [0, 1]
seeds: 3
)";

CliResult runShell(const std::string& command) {
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The tool's absolute path ("" if absent): PATH, then the sbin folders a non-login PATH lacks.
std::string findTool(const std::string& name) {
  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  path += ":/usr/sbin:/sbin:/usr/local/sbin";
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const fs::path candidate = fs::path(path.substr(start, end - start)) / name;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(fd);
  return port;
}

/// The start (where a daemon says why it stops) and the end of a log.
std::string excerpt(const fs::path& file, std::size_t bytes = 1500) {
  const std::string text = readFile(file);
  const std::string body = text.size() <= 2 * bytes ? text
                                                    : text.substr(0, bytes) + "\n...\n" +
                                                          text.substr(text.size() - bytes);
  return "--- " + file.string() + " ---\n" + body;
}

/// A process we started, in its own process group; stopped (TERM, then KILL) and reaped on
/// destruction, so a failing test leaves no daemon behind.
class Daemon {
 public:
  Daemon(const std::vector<std::string>& argv, const fs::path& log) {
    std::vector<char*> args;  // built before fork: the child only calls async-signal-safe code
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ > 0) ::setpgid(pid_, pid_);  // both sides: no kill(-pid) before the child's own
    if (pid_ == 0) {
      ::setpgid(0, 0);
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // a test killed by a timeout takes its daemons along
      const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = ::open("/dev/null", O_RDONLY);
      ::dup2(in, 0);
      ::dup2(out, 1);
      ::dup2(out, 2);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;
  ~Daemon() { stop(); }

  bool alive() const {
    siginfo_t info{};
    return pid_ > 0 && ::waitid(P_PID, pid_, &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == 0;
  }

  void stop() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (alive() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(20ms);
    ::kill(-pid_, SIGKILL);  // what is left of the group (slurmctld's slurmscriptd), or all
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

/// munged + slurmctld + slurmd for this host, everything under `dir`.
class Cluster {
 public:
  explicit Cluster(const fs::path& dir) : dir_(dir) {}
  ~Cluster() {
    for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) (*it)->stop();
    ::unsetenv("SLURM_CONF");
  }

  /// Empty on success, else why, with every daemon's log.
  std::string start() {
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    host_ = std::string(name).substr(0, std::string(name).find('.'));
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    writeKey();
    writeConfig();
    ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);  // for every slurm command
    const fs::path sock = dir_ / "munge.sock";
    spawn({findTool("munged"), "-F", "--key-file=" + (dir_ / "munge.key").string(),
           "--socket=" + sock.string(), "--pid-file=" + (dir_ / "munged.pid").string(),
           "--log-file=" + (dir_ / "munged.log").string(),
           "--seed-file=" + (dir_ / "munged.seed").string()},
          "munged.out");
    if (!waitUntil([&] { return fs::exists(sock); }, 30s)) return failure("munged: no socket");
    spawn({findTool("slurmctld"), "-D"}, "slurmctld.out");
    if (!waitUntil(
            [] {
              return runShell("scontrol ping 2>/dev/null").output.find("UP") != std::string::npos;
            },
            60s)) {
      return failure("slurmctld does not answer scontrol ping");
    }
    spawn({findTool("slurmd"), "-D", "-N", host_}, "slurmd.out");
    if (!waitUntil(
            [&] {
              return runShell("sinfo -h -o %T -n " + host_ + " 2>/dev/null").output == "idle\n";
            },
            60s)) {
      return failure("node " + host_ + " does not become idle");
    }
    return "";
  }

  /// Polls `ready` (Slurm reports no events) until true, the timeout, or a daemon's death.
  bool waitUntil(const std::function<bool()>& ready, std::chrono::seconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!ready()) {
      for (const auto& d : daemons_) {
        if (!d->alive()) return false;
      }
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(100ms);
    }
    return true;
  }

  /// Every daemon's log, for a failure message.
  std::string logs() const {
    std::string s;
    for (const char* f :
         {"munged.out", "slurmctld.out", "slurmctld.log", "slurmd.out", "slurmd.log"}) {
      if (fs::exists(dir_ / f)) s += excerpt(dir_ / f) + "\n";
    }
    return s;
  }

 private:
  void spawn(const std::vector<std::string>& argv, const std::string& log) {
    daemons_.push_back(std::make_unique<Daemon>(argv, dir_ / log));
  }
  std::string failure(const std::string& what) const {
    return what + " (cluster in " + dir_.string() + ")\n" + logs();
  }
  void writeKey() const {
    std::ifstream random("/dev/urandom", std::ios::binary);
    std::string key(1024, '\0');
    random.read(key.data(), static_cast<std::streamsize>(key.size()));
    std::ofstream(dir_ / "munge.key", std::ios::binary) << key;
    fs::permissions(dir_ / "munge.key", fs::perms::owner_read | fs::perms::owner_write);
  }
  void writeConfig() const {
    const std::string d = dir_.string();
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    std::ofstream(dir_ / "slurm.conf")
        << "ClusterName=slungsimtest\nSlurmctldHost=" << host_ << "(127.0.0.1)\n"
        << "SlurmUser=root\nSlurmdUser=root\n"
        << "SlurmctldPort=" << freeLoopbackPort() << "\nSlurmdPort=" << freeLoopbackPort() << "\n"
        << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << d << "/munge.sock\n"
        << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
        << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nMpiDefault=none\n"
        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
        << "SchedulerType=sched/builtin\nReturnToService=2\nMailProg=/bin/true\n"
        << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
        << "NodeName=" << host_
        << " NodeAddr=127.0.0.1 CPUs=" << std::thread::hardware_concurrency() << " State=UNKNOWN\n"
        << "PartitionName=debug Nodes=" << host_ << " Default=YES MaxTime=INFINITE State=UP\n";
  }

  fs::path dir_;
  std::string host_;
  std::vector<std::unique_ptr<Daemon>> daemons_;
};

/// Every JobState of a job (one per array task), from slurmctld's memory (no accounting here).
std::vector<std::string> jobStates(const std::string& job_id) {
  const std::string text = runShell("scontrol -o show job " + job_id + " 2>/dev/null").output;
  std::vector<std::string> states;
  static const std::regex state(R"(JobState=(\w+))");
  for (std::sregex_iterator it(text.begin(), text.end(), state), end; it != end; ++it) {
    states.push_back((*it)[1]);
  }
  return states;
}

bool finished(const std::vector<std::string>& states) {
  static const std::vector<std::string> running = {"PENDING",    "RUNNING",   "CONFIGURING",
                                                   "COMPLETING", "SUSPENDED", "REQUEUED",
                                                   "RESIZING",   "SIGNALING", "STAGE_OUT"};
  if (states.empty()) return false;
  for (const std::string& s : states) {
    if (std::find(running.begin(), running.end(), s) != running.end()) return false;
  }
  return true;
}

std::string joined(const std::vector<std::string>& states) {
  std::string s;
  for (const std::string& x : states) s += x + " ";
  return s;
}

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
    const auto r = runShell(kCli + " sweep slurm " + experiment + " --out " + d + " --tasks 3");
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

TEST_F(SlurmCluster, ArrayJobAndItsMergeJobGiveTheLocalTable) {
  const std::string d = out("swept");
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
  const auto r = runShell("sbatch --parsable --array=0,2 " + d + "/sweep.sbatch 2>&1");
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

}  // namespace
}  // namespace slungsim
