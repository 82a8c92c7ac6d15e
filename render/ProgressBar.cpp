#include "render/ProgressBar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace slungsim {

ProgressBar::ProgressBar(std::string label, std::int64_t total, std::FILE* stream,
                         std::optional<bool> enabled)
    : label_(std::move(label)),
      total_(std::max<std::int64_t>(total, 1)),
      stream_(stream),
      enabled_(enabled.value_or(stream && ::isatty(::fileno(stream)) == 1)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  finish();
}

std::string ProgressBar::line(std::int64_t done, double elapsed_s) const {
  const double frac = std::clamp(static_cast<double>(done) / total_, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(std::floor(frac * kWidth));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  const double rate = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  char tail[96];
  if (rate > 0.0 && done < total_) {
    std::snprintf(tail, sizeof tail, "%3d%%  %lld/%lld  %.1f/s  ETA %.0f s",
                  static_cast<int>(frac * 100.0), static_cast<long long>(done),
                  static_cast<long long>(total_), rate, (total_ - done) / rate);
  } else {
    std::snprintf(tail, sizeof tail, "%3d%%  %lld/%lld  %.1f/s", static_cast<int>(frac * 100.0),
                  static_cast<long long>(done), static_cast<long long>(total_), rate);
  }
  return label_ + " [" + bar + "] " + tail;
}

void ProgressBar::update(std::int64_t done) {
  last_done_ = done;
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const int percent = static_cast<int>(100.0 * std::clamp(double(done) / total_, 0.0, 1.0));
  if (percent == last_percent_ && now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_percent_ = percent;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stream_, "\r%s\033[K", line(done, elapsed).c_str());
  std::fflush(stream_);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stream_, "\r%s\033[K\n", line(last_done_, elapsed).c_str());
  std::fflush(stream_);
}

}  // namespace slungsim
