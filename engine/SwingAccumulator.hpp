#pragma once
// One swing signal's metrics (peak, when, RMS, settling, envelope after the peak), overall and
// after each abrupt stop, accumulated one sample at a time in O(number of stops) memory.
// MetricsAccumulator keeps one per signal: |alpha|, |beta| and the swing magnitude
// sqrt(alpha^2 + beta^2). The definitions are those of Metrics.hpp, for any non-negative signal.

#include <cstddef>
#include <optional>
#include <vector>

#include "engine/Metrics.hpp"

namespace slungsim {

/// The response of one swing signal over a window (the run, or the window after one stop).
struct SwingResponse {
  double peak_rad = 0.0;     ///< max of the signal in the window
  double peak_time_s = 0.0;  ///< when (the window's start if it never exceeds 0)
  /// Envelope after_peak_delay_s after the peak; empty unless the samples reach the end of
  /// that window (a run that ends first has no such value, and it must not read as 0).
  std::optional<double> after_peak_rad;
  double settling_time_s = 0.0;  ///< from the window's start; Metrics::kNever if it never settles
};

class SwingAccumulator {
 public:
  /// `stop_times_s`: ascending; the windows are those of MetricsAccumulator.
  SwingAccumulator(const std::vector<double>& stop_times_s, const MetricsOptions& options);

  /// `magnitude` >= 0 (|alpha|, |beta|, ...); samples in time order.
  void add(double t_s, double magnitude);

  /// Over everything added so far (settling measured from the first sample).
  SwingResponse overall() const;
  /// RMS of the magnitude over the samples (0 without samples).
  double rms() const;
  /// The response after stop k (valid for every k < number of stops).
  SwingResponse stop(std::size_t k) const;

 private:
  /// Max of the signal over a time window [from, to].
  struct WindowPeak {
    double from_s = 0.0, to_s = -1.0;
    double peak_rad = 0.0;
    void add(double t_s, double value) {
      if (t_s >= from_s && t_s <= to_s && value > peak_rad) peak_rad = value;
    }
    /// The peak, if samples up to `last_t_s` cover the whole window. Sample times are tick
    /// counts times a period, the window's end a sum of such times and options: they agree to
    /// round-off, far below any log period.
    std::optional<double> peakIfCovered(double last_t_s) const {
      constexpr double kTimeRoundOff_s = 1e-9;
      if (to_s < from_s || last_t_s < to_s - kTimeRoundOff_s) return std::nullopt;
      return peak_rad;
    }
  };
  /// The last time the signal was at or above the threshold within a window.
  struct Settling {
    bool any = false;
    double last_above_s = -1.0, last_t_s = 0.0;
  };
  struct StopState {
    double stop_time_s = 0.0;
    double window_end_s = 0.0;
    double peak_rad = 0.0, peak_time_s = 0.0;
    WindowPeak after_peak;
    Settling settling;
  };

  WindowPeak afterPeakWindow(double peak_time_s) const;
  void addToSettling(Settling& s, double t_s, double value) const;
  double settlingTime(const Settling& s, double from_s) const;
  void addToStop(StopState& stop, double t_s, double value) const;

  MetricsOptions options_;
  std::vector<StopState> stops_;
  std::size_t first_open_stop_ = 0;  ///< stops before this one can no longer change

  std::size_t count_ = 0;
  double first_t_s_ = 0.0, last_t_s_ = 0.0;
  double sum_squares_ = 0.0;
  double peak_rad_ = 0.0, peak_time_s_ = 0.0;
  WindowPeak after_overall_peak_;
  Settling overall_settling_;
};

}  // namespace slungsim
