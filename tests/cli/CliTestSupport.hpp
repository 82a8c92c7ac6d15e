#pragma once
// Runs the slungsim binary as a user would and captures exit code and output.

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace slungsim::testing {

/// A clang ASan/UBSan build (scripts/sanitize.sh), which may round differently from the Release
/// GCC build that byte pins (PinnedTelemetry, PinnedSummary) are taken with.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif
#else
inline constexpr bool kSanitizerBuild = false;
#endif

struct CliResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs a shell command and captures its exit code and stdout (redirect stderr in `command`).
inline CliResult runShell(const std::string& command) {
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CliResult runCli(const std::string& args) {
  return runShell(std::string(SLUNGSIM_CLI_PATH) + " " + args + " 2>&1");
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The number of newline characters in `text` (a CSV's header plus its rows).
inline int countLines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// A fresh empty folder under the system temp dir, removed on destruction.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("slungsim-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

/// Waits until `ready()` holds, re-checking it each time an entry of `dir` is created, written,
/// closed or renamed (inotify), never on a fixed interval. `dir` must exist. Returns false if
/// `timeout` passes first, or if the process `pid` (when > 0) exits first (checked at least every
/// 100 ms: a process may exit without touching `dir`).
inline bool waitFor(const std::filesystem::path& dir, const std::function<bool()>& ready,
                    std::chrono::milliseconds timeout, pid_t pid = 0) {
  const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) return ready();
  inotify_add_watch(
      fd, dir.c_str(),
      IN_CREATE | IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_DELETE);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool ok = ready();  // after the watch: no event between this check and poll() is lost
  while (!ok) {
    if (pid > 0) {
      siginfo_t info{};  // has it exited? (WNOWAIT: leave it to the caller to reap)
      if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
          info.si_pid == pid) {
        break;
      }
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    const long wait_ms = pid > 0 ? std::min<long>(left.count(), 100) : left.count();
    if (poll(&p, 1, static_cast<int>(wait_ms)) > 0) {
      alignas(inotify_event) char events[4096];
      while (read(fd, events, sizeof events) > 0) {
      }
    }
    ok = ready();
  }
  close(fd);
  return ok;
}

/// Size of `path` in bytes, or -1 if it does not exist.
inline long long fileSize(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return ec ? -1 : static_cast<long long>(size);
}

/// Starts slungsim with `args` (one word each) without waiting, stdout to /dev/null and stderr to
/// `stderr_path`. Returns the pid (-1 if it could not start).
inline pid_t spawnCli(const std::vector<std::string>& args,
                      const std::filesystem::path& stderr_path) {
  std::vector<std::string> words = {SLUNGSIM_CLI_PATH};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// Waits for a process started by spawnCli(); its exit code, or -1 if it did not exit normally.
inline int waitExitCode(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Has the process `pid` (a child of this one) exited? Leaves it to the caller to reap (WNOWAIT).
inline bool hasExited(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
         info.si_pid == pid;
}

/// The exclusive flock a run takes on its output folder to rename its files (OutputFiles.hpp),
/// taken by the test: while it is held, a run that has finished simulating must wait.
class HeldFolderLock {
 public:
  explicit HeldFolderLock(const std::filesystem::path& dir)
      : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    held_ = fd_ >= 0 && ::flock(fd_, LOCK_EX) == 0;
  }
  ~HeldFolderLock() { release(); }
  HeldFolderLock(const HeldFolderLock&) = delete;
  HeldFolderLock& operator=(const HeldFolderLock&) = delete;
  bool held() const { return held_; }
  void release() {
    if (fd_ >= 0) ::close(fd_);  // closing the descriptor drops the lock
    fd_ = -1;
    held_ = false;
  }

 private:
  int fd_ = -1;
  bool held_ = false;
};

/// The pids that /proc/locks shows blocked ("->") waiting for a flock on `dir`'s inode.
inline std::set<pid_t> pidsWaitingForFlockOn(const std::filesystem::path& dir) {
  struct stat st {};
  std::set<pid_t> waiting;
  if (::stat(dir.c_str(), &st) != 0) return waiting;
  // A line: "3: -> FLOCK  ADVISORY  WRITE <pid> <major>:<minor>:<inode> 0 EOF".
  std::ifstream locks("/proc/locks");
  std::string inode = ":";  // appended: GCC 12 warns (-Wrestrict) on ":" + s
  inode += std::to_string(st.st_ino);
  for (std::string line; std::getline(locks, line);) {
    std::istringstream words(line);
    std::string ordinal, arrow, kind, mode, access, device;
    long pid = 0;
    if (!(words >> ordinal >> arrow >> kind >> mode >> access >> pid >> device)) continue;
    const bool same_inode = device.size() > inode.size() &&
                            device.compare(device.size() - inode.size(), inode.size(), inode) == 0;
    if (arrow == "->" && kind == "FLOCK" && same_inode) waiting.insert(static_cast<pid_t>(pid));
  }
  return waiting;
}

/// Waits until every process in `pids` is blocked waiting for a flock on `dir`. /proc/locks
/// sends no notification, so it is re-read every 10 ms (the event is the kernel's record of the
/// waiter, not a guess at how long the run takes). False if a process exits first or after
/// `timeout`.
inline bool waitUntilBlockedOnFlock(const std::filesystem::path& dir,
                                    const std::vector<pid_t>& pids,
                                    std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::set<pid_t> waiting = pidsWaitingForFlockOn(dir);
    bool all = true;
    for (pid_t pid : pids) {
      if (hasExited(pid)) return false;
      all = all && waiting.count(pid) > 0;
    }
    if (all) return true;
    ::poll(nullptr, 0, 10);
  }
  return false;
}

/// `p` in single quotes for a shell command line.
inline std::string shellQuoted(const std::filesystem::path& p) {
  std::string out = "'";  // appended piecewise: GCC 12 warns (-Wrestrict) on "'" + s + "'"
  out += p.string();
  out += '\'';
  return out;
}

/// The name of the k-th PNG frame a render writes (frames/frame_000000.png, ...).
inline std::string frameName(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", k);
  return name;
}

inline std::string world(const std::string& name) {
  return std::string(SLUNGSIM_SOURCE_DIR) + "/worlds/" + name + ".yaml";
}

}  // namespace slungsim::testing
