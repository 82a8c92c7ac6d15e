#include "engine/SwingAccumulator.hpp"

#include <algorithm>
#include <cmath>

namespace slungsim {

SwingAccumulator::SwingAccumulator(const std::vector<double>& stop_times_s,
                                   const MetricsOptions& options)
    : options_(options) {
  stops_.resize(stop_times_s.size());
  for (std::size_t k = 0; k < stop_times_s.size(); ++k) {
    StopState& s = stops_[k];
    s.stop_time_s = s.peak_time_s = stop_times_s[k];
    s.window_end_s = stop_times_s[k] + options_.stop_window_s;
    if (k + 1 < stop_times_s.size()) {
      // The window ends just before the next stop: that stop's swing is not this one's.
      s.window_end_s = std::min(s.window_end_s, stop_times_s[k + 1] - 1e-9);
    }
  }
}

SwingAccumulator::WindowPeak SwingAccumulator::afterPeakWindow(double peak_time_s) const {
  const double from = peak_time_s + options_.after_peak_delay_s;
  return {from, from + options_.after_peak_window_s, 0.0};
}

void SwingAccumulator::addToSettling(Settling& s, double t_s, double value) const {
  s.any = true;
  s.last_t_s = t_s;
  if (value >= options_.settle_threshold_rad) s.last_above_s = t_s;
}

/// Time from `from_s` after which the signal stays below the threshold. kNever if it has not
/// stayed below for at least the dwell by the end of the window (a swing merely crossing zero
/// at the end of the run has not settled).
double SwingAccumulator::settlingTime(const Settling& s, double from_s) const {
  if (!s.any) return Metrics::kNever;
  if (s.last_above_s < 0) return 0.0;  // below the threshold throughout
  if (s.last_t_s - s.last_above_s < options_.settle_dwell_s) return Metrics::kNever;
  return s.last_above_s - from_s;
}

void SwingAccumulator::addToStop(StopState& stop, double t_s, double value) const {
  if (t_s >= stop.stop_time_s && t_s <= stop.window_end_s) {
    if (value > stop.peak_rad) {
      stop.peak_rad = value;
      stop.peak_time_s = t_s;
      // A new peak: the "after the peak" window starts later, and only later samples count.
      stop.after_peak = afterPeakWindow(stop.peak_time_s);
    }
    addToSettling(stop.settling, t_s, value);
  }
  if (stop.after_peak.to_s < stop.after_peak.from_s) {
    // No sample in the stop window yet: the window after the (initial) peak time.
    stop.after_peak = afterPeakWindow(stop.peak_time_s);
  }
  stop.after_peak.add(t_s, value);
}

void SwingAccumulator::add(double t_s, double value) {
  if (count_ == 0) first_t_s_ = t_s;
  last_t_s_ = t_s;
  ++count_;
  if (value > peak_rad_) {
    peak_rad_ = value;
    peak_time_s_ = t_s;
    after_overall_peak_ = afterPeakWindow(peak_time_s_);
  }
  after_overall_peak_.add(t_s, value);
  addToSettling(overall_settling_, t_s, value);
  sum_squares_ += value * value;

  // Stops whose windows (and the window after their peak) lie before t can no longer change.
  while (first_open_stop_ < stops_.size()) {
    const StopState& s = stops_[first_open_stop_];
    const double latest = std::max(s.window_end_s, s.stop_time_s + options_.stop_window_s) +
                          options_.after_peak_delay_s + options_.after_peak_window_s;
    if (latest >= t_s) break;
    ++first_open_stop_;
  }
  for (std::size_t k = first_open_stop_; k < stops_.size() && stops_[k].stop_time_s <= t_s; ++k) {
    addToStop(stops_[k], t_s, value);
  }
}

SwingResponse SwingAccumulator::overall() const {
  SwingResponse r;
  if (count_ == 0) return r;
  r.peak_rad = peak_rad_;
  r.peak_time_s = peak_time_s_;
  r.after_peak_rad = after_overall_peak_.peakIfCovered(last_t_s_);
  r.settling_time_s = settlingTime(overall_settling_, first_t_s_);
  return r;
}

double SwingAccumulator::rms() const {
  return count_ == 0 ? 0.0 : std::sqrt(sum_squares_ / static_cast<double>(count_));
}

SwingResponse SwingAccumulator::stop(std::size_t k) const {
  const StopState& s = stops_.at(k);
  return {s.peak_rad, s.peak_time_s, s.after_peak.peakIfCovered(last_t_s_),
          settlingTime(s.settling, s.stop_time_s)};
}

}  // namespace slungsim
