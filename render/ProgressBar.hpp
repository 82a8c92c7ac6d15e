#pragma once
// A one-line progress bar for long renders: "render [#####.....]  42%  1234/2934  61.2 fps  ETA 27
// s". Quiet unless the stream is a terminal (override with `enabled`). Redraws only when the
// percentage changes or every 0.25 s, and ends the line in finish() (or the destructor).

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace slungsim {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::int64_t total, std::FILE* stream = stderr,
              std::optional<bool> enabled = std::nullopt);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::int64_t done);
  void finish();
  bool enabled() const { return enabled_; }
  /// The text of the bar for `done` items after `elapsed_s` (no terminal control characters).
  std::string line(std::int64_t done, double elapsed_s) const;

 private:
  std::string label_;
  std::int64_t total_;
  std::FILE* stream_;
  bool enabled_;
  bool finished_ = false;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::int64_t last_done_ = 0;
};

}  // namespace slungsim
