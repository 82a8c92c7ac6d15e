#pragma once
// Runs code, or a command, under hard limits (512 MB of address space, 5 s of CPU, 10 s of wall
// time), so that a test of "this input is rejected at once" FAILS when the code under test hangs
// or allocates without bound, instead of eating the shared machine. The limits are far above
// what a rejection needs (milliseconds, a few MB) and far below what yaml-cpp 0.7's runaway
// document loop reaches (3.8 GB after 14 s).
//
// Under AddressSanitizer the address-space limit is left out: ASan reserves terabytes of shadow
// address space up front. The CPU and wall-time limits still bound the child.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <exception>
#include <functional>
#include <string>

namespace slungsim::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

inline constexpr rlim_t kBoundedAddressSpace_bytes = rlim_t{512} << 20;
inline constexpr rlim_t kBoundedCpu_s = 5;
inline constexpr unsigned kBoundedWall_s = 10;

struct BoundedRun {
  std::string output;      ///< what the body returned (or "exception: what()")
  bool finished = false;   ///< the child exited by itself (no limit, no signal killed it)
  double elapsed_s = 0.0;  ///< wall time from the fork to the child's end
};

/// Applies the limits to the calling process (a forked child).
inline void applyBounds() {
  const rlimit cpu{kBoundedCpu_s, kBoundedCpu_s};
  setrlimit(RLIMIT_CPU, &cpu);  // SIGXCPU ends a busy loop
  if (!kAddressSanitizer) {
    const rlimit as{kBoundedAddressSpace_bytes, kBoundedAddressSpace_bytes};
    setrlimit(RLIMIT_AS, &as);  // an allocation past it fails (std::bad_alloc)
  }
  alarm(kBoundedWall_s);  // SIGALRM ends anything else
}

/// Runs `body` in a forked child under the limits and returns what it returned. Waits for the
/// child's end (its pipe closing), not for a fixed time.
inline BoundedRun runBounded(const std::function<std::string()>& body) {
  BoundedRun run;
  int fds[2];
  if (pipe(fds) != 0) return run;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    applyBounds();
    std::string out;
    try {
      out = body();
    } catch (const std::exception& e) {
      out = std::string("exception: ") + e.what();
    } catch (...) {
      out = "exception: not derived from std::exception";
    }
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t n = write(fds[1], out.data() + done, out.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    _exit(0);  // no atexit handlers, no test framework teardown in the child
  }
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    return run;
  }
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) run.output.append(buffer, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  run.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return run;
}

/// `command` prefixed so that it runs under the same limits (util-linux prlimit and timeout).
inline std::string boundedCommand(const std::string& command) {
  std::string limits = "prlimit --cpu=" + std::to_string(kBoundedCpu_s);
  if (!kAddressSanitizer) limits += " --as=" + std::to_string(kBoundedAddressSpace_bytes);
  return "timeout -s KILL " + std::to_string(kBoundedWall_s) + " " + limits + " " + command;
}

}  // namespace slungsim::testing
