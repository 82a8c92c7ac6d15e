#pragma once
// The run's metrics (Metrics.hpp), computed one sample at a time as the run goes, so no sample
// needs to be kept: O(number of abrupt stops) memory for any duration. computeMetrics() over a
// vector of samples is this accumulator fed in order; both give the same bits.

#include <vector>

#include "engine/Metrics.hpp"

namespace slungsim {

class MetricsAccumulator {
 public:
  /// `stop_times_s`: the reference's abrupt velocity changes, ascending.
  MetricsAccumulator(std::vector<double> stop_times_s, double max_rotor_thrust_N,
                     const MetricsOptions& options = {});

  /// Samples must come in time order.
  void add(const SimSample& sample);
  /// The metrics of everything added so far.
  Metrics result() const;

 private:
  /// Max |alpha| over a time window [from, to].
  struct WindowPeak {
    double from_s = 0.0, to_s = -1.0;
    double peak_rad = 0.0;
    void add(double t_s, double abs_alpha_rad) {
      if (t_s >= from_s && t_s <= to_s && abs_alpha_rad > peak_rad) peak_rad = abs_alpha_rad;
    }
  };
  /// The last time |alpha| was at or above the threshold within a window.
  struct Settling {
    bool any = false;
    double last_above_s = -1.0, last_t_s = 0.0;
  };
  struct StopState {
    StopResponse response;
    double window_end_s = 0.0;
    WindowPeak after_peak;
    Settling settling;
  };

  void addToSettling(Settling& s, double t_s, double abs_alpha_rad) const;
  double settlingTime(const Settling& s, double from_s) const;
  void addToStop(StopState& stop, double t_s, double abs_alpha_rad) const;
  void integrateEfforts(const SimSample& held, double dt_s);

  MetricsOptions options_;
  double max_rotor_thrust_N_;
  std::vector<StopState> stops_;
  std::size_t first_open_stop_ = 0;  ///< stops before this one can no longer change

  Metrics m_;
  std::size_t count_ = 0;
  double first_t_s_ = 0.0;
  double sum_a2_ = 0.0, sum_e2_ = 0.0, sum_w_ = 0.0;
  WindowPeak after_overall_peak_;
  Settling overall_settling_;
  bool have_previous_ = false;
  SimSample previous_;
};

}  // namespace slungsim
