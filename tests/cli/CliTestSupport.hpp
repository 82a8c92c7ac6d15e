#pragma once
// Runs the slungsim binary as a user would and captures exit code and output.

#include <poll.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace slungsim::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

inline CliResult runCli(const std::string& args) {
  const std::string command = std::string(SLUNGSIM_CLI_PATH) + " " + args + " 2>&1";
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

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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

/// Waits, without polling on a timer, until `ready()` is true: re-checks after every change to
/// the files of `dir` (inotify) or to the process `pid` (its exit). Returns false on timeout or
/// when `pid` (if > 0) exits first. Tests wait for events this way, never for a fixed time.
inline bool waitFor(const std::filesystem::path& dir, const std::function<bool()>& ready,
                    std::chrono::milliseconds timeout, pid_t pid = 0) {
  const int fd = inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
  if (fd < 0) return false;
  inotify_add_watch(fd, dir.c_str(), IN_CREATE | IN_MODIFY | IN_MOVED_TO | IN_CLOSE_WRITE);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool ok = false;
  while (!(ok = ready())) {
    if (pid > 0 && ::waitpid(pid, nullptr, WNOHANG | WNOWAIT | __WALL) == pid) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    // Wake on a file event; re-check the child at least every 100 ms (it may exit quietly).
    if (::poll(&p, 1, static_cast<int>(std::min<long>(left.count(), 100))) > 0) {
      std::array<char, 4096> events{};
      while (::read(fd, events.data(), events.size()) > 0) {
      }
    }
  }
  ::close(fd);
  return ok;
}

inline std::uintmax_t fileSize(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return ec ? 0 : size;
}

inline std::string world(const std::string& name) {
  return std::string(SLUNGSIM_SOURCE_DIR) + "/worlds/" + name + ".yaml";
}

}  // namespace slungsim::testing
