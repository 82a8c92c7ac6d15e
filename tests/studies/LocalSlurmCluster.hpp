#pragma once
// A throwaway one-node Slurm cluster for tests: munged with its own key, slurmctld and slurmd,
// every file in one folder, ports free on loopback (a daemon that finds its port taken after it
// was found free is started again on new ports), SLURM_CONF set for every slurm command the
// test runs. The daemons are processes of the test, stopped by pid (and by PDEATHSIG if the
// test dies); a cluster that does not start says why, with the daemons' logs.
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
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
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"

namespace slungsim::testing {

/// The command's exit code and stdout (add 2>&1 for stderr).

/// The tool's absolute path ("" if absent): PATH, then the sbin folders a non-login PATH lacks.
inline std::string findTool(const std::string& name) {
  std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  path += ":/usr/sbin:/sbin:/usr/local/sbin";
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const std::filesystem::path candidate =
        std::filesystem::path(path.substr(start, end - start)) / name;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

inline int freeLoopbackPort() {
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
inline std::string excerpt(const std::filesystem::path& file, std::size_t bytes = 1500) {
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
  Daemon(const std::vector<std::string>& argv, const std::filesystem::path& log) {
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
    // Readable once the daemon exits: what stop() and Cluster::waitUntil wait on.
    if (pid_ > 0) pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;
  ~Daemon() { stop(); }

  bool alive() const {
    siginfo_t info{};
    return pid_ > 0 && ::waitid(P_PID, pid_, &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == 0;
  }

  /// The pidfd of the running daemon (-1 when there is none).
  int exitFd() const { return pidfd_; }

  void stop() {
    if (pid_ <= 0) return;
    // Wait for the daemon's exit itself (its pidfd becomes readable), at most 20 s.
    ::kill(-pid_, SIGTERM);
    if (pidfd_ >= 0) {
      pollfd exited{pidfd_, POLLIN, 0};
      ::poll(&exited, 1, 20000);
      ::close(pidfd_);
      pidfd_ = -1;
    }
    ::kill(-pid_, SIGKILL);  // what is left of the group (slurmctld's slurmscriptd), or all
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int pidfd_ = -1;
};

/// munged + slurmctld + slurmd for this host, everything under `dir`.
class Cluster {
 public:
  explicit Cluster(const std::filesystem::path& dir) : dir_(dir) {}
  ~Cluster() {
    // Jobs of a failed test would outlive slurmd in their slurmstepd: end them first.
    if (daemons_.size() == 3 && daemons_.back()->alive()) {
      runShell("scancel --quiet --full --user=root 2>/dev/null");
    }
    for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) (*it)->stop();
    ::unsetenv("SLURM_CONF");
  }

  /// Empty on success, else why, with every daemon's log.
  std::string start() {
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    host_ = std::string(name).substr(0, std::string(name).find('.'));
    std::filesystem::permissions(
        dir_, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                  std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                  std::filesystem::perms::others_exec);
    writeKey();
    ::setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);  // for every slurm command
    const std::filesystem::path sock = dir_ / "munge.sock";
    spawn({findTool("munged"), "-F", "--key-file=" + (dir_ / "munge.key").string(),
           "--socket=" + sock.string(), "--pid-file=" + (dir_ / "munged.pid").string(),
           "--log-file=" + (dir_ / "munged.log").string(),
           "--seed-file=" + (dir_ / "munged.seed").string()},
          "munged.out");
    if (!waitUntil([&] { return std::filesystem::exists(sock); }, std::chrono::seconds(30)))
      return failure("munged: no socket");
    // A port found free is only free when asked: another process (another test's cluster) may
    // bind it before slurmctld or slurmd does. That daemon then stops saying so, and both are
    // started again on new ports.
    constexpr int kAttempts = 5;
    for (int attempt = 1;; ++attempt) {
      ctld_port_ = port_source_();
      slurmd_port_ = port_source_();
      writeConfig();
      const std::string why = startSlurm();
      if (why.empty()) return "";
      if (attempt == kAttempts || !portTaken()) return why;
      ++bind_retries_;
      while (daemons_.size() > 1) {  // munged stays
        daemons_.back()->stop();
        daemons_.pop_back();
      }
      for (const char* log : {"slurmctld.log", "slurmd.log"}) std::filesystem::remove(dir_ / log);
    }
  }

  /// Where the daemons' ports come from (freeLoopbackPort; a test may hand out a busy one).
  void setPortSource(std::function<int()> source) { port_source_ = std::move(source); }
  /// How often the daemons were started again because a port was taken.
  int bindRetries() const { return bind_retries_; }

  /// Until `ready`, the timeout, or a daemon's death. A daemon's exit is an event (its pidfd
  /// becomes readable, and the wait ends at once); Slurm's state is not, so `ready` is asked
  /// again whenever 100 ms pass without one.
  bool waitUntil(const std::function<bool()>& ready, std::chrono::seconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::vector<pollfd> exits;
    for (const auto& d : daemons_) {
      if (d->exitFd() >= 0) exits.push_back({d->exitFd(), POLLIN, 0});
    }
    while (!ready()) {
      for (const auto& d : daemons_) {
        if (!d->alive()) return false;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      const int wait_ms = static_cast<int>(std::min<long long>(100, left.count()));
      if (::poll(exits.data(), exits.size(), wait_ms) > 0) return false;  // a daemon exited
    }
    return true;
  }

  /// Every daemon's log, for a failure message.
  std::string logs() const {
    std::string s;
    for (const char* f :
         {"munged.out", "slurmctld.out", "slurmctld.log", "slurmd.out", "slurmd.log"}) {
      if (std::filesystem::exists(dir_ / f)) s += excerpt(dir_ / f) + "\n";
    }
    return s;
  }

 private:
  /// slurmctld, then slurmd, each until it answers; empty on success, else why.
  std::string startSlurm() {
    spawn({findTool("slurmctld"), "-D"}, "slurmctld.out");
    if (!waitUntil(
            [] {
              return runShell("scontrol ping 2>/dev/null").output.find("UP") != std::string::npos;
            },
            std::chrono::seconds(60))) {
      return failure("slurmctld does not answer scontrol ping");
    }
    spawn({findTool("slurmd"), "-D", "-N", host_}, "slurmd.out");
    if (!waitUntil(
            [&] {
              return runShell("sinfo -h -o %T -n " + host_ + " 2>/dev/null").output == "idle\n";
            },
            std::chrono::seconds(60))) {
      return failure("node " + host_ + " does not become idle");
    }
    return "";
  }

  /// A daemon stopped because its port was taken (Slurm logs the bind's EADDRINUSE).
  bool portTaken() const {
    for (const char* f : {"slurmctld.out", "slurmctld.log", "slurmd.out", "slurmd.log"}) {
      if (readFile(dir_ / f).find("Address already in use") != std::string::npos) return true;
    }
    return false;
  }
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
    std::filesystem::permissions(dir_ / "munge.key", std::filesystem::perms::owner_read |
                                                         std::filesystem::perms::owner_write);
  }
  void writeConfig() const {
    const std::string d = dir_.string();
    std::filesystem::create_directories(dir_ / "state");
    std::filesystem::create_directories(dir_ / "spool");
    std::ofstream(dir_ / "slurm.conf")
        << "ClusterName=slungsimtest\nSlurmctldHost=" << host_ << "(127.0.0.1)\n"
        << "SlurmUser=root\nSlurmdUser=root\n"
        << "SlurmctldPort=" << ctld_port_ << "\nSlurmdPort=" << slurmd_port_ << "\n"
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

  std::filesystem::path dir_;
  std::string host_;
  std::vector<std::unique_ptr<Daemon>> daemons_;
  std::function<int()> port_source_ = freeLoopbackPort;
  int ctld_port_ = 0, slurmd_port_ = 0, bind_retries_ = 0;
};

/// Every JobState of a job (one per array task), from slurmctld's memory (no accounting here).
inline std::vector<std::string> jobStates(const std::string& job_id) {
  const std::string text = runShell("scontrol -o show job " + job_id + " 2>/dev/null").output;
  std::vector<std::string> states;
  static const std::regex state(R"(JobState=(\w+))");
  for (std::sregex_iterator it(text.begin(), text.end(), state), end; it != end; ++it) {
    states.push_back((*it)[1]);
  }
  return states;
}

inline bool finished(const std::vector<std::string>& states) {
  static const std::vector<std::string> running = {"PENDING",    "RUNNING",   "CONFIGURING",
                                                   "COMPLETING", "SUSPENDED", "REQUEUED",
                                                   "RESIZING",   "SIGNALING", "STAGE_OUT"};
  if (states.empty()) return false;
  for (const std::string& s : states) {
    if (std::find(running.begin(), running.end(), s) != running.end()) return false;
  }
  return true;
}

inline std::string joined(const std::vector<std::string>& states) {
  std::string s;
  for (const std::string& x : states) s += x + " ";
  return s;
}

}  // namespace slungsim::testing
