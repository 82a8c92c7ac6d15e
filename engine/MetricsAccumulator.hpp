#pragma once
// The run's metrics (Metrics.hpp), computed one sample at a time as the run goes, so no sample
// needs to be kept: O(number of abrupt stops) memory for any duration. computeMetrics() over a
// vector of samples is this accumulator fed in order; both give the same bits.

#include <vector>

#include "engine/Metrics.hpp"
#include "engine/SwingAccumulator.hpp"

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
  void integrateEfforts(const SimSample& held, double dt_s);
  void addRotorBounds(const SimSample& x);

  /// Whether a rotor's command is at a bound, and when it last left one.
  struct RotorBound {
    bool at_bound = false, has_left = false;
    double left_t_s = 0.0;
    int run = 0;  ///< re-hits in a row so far
  };

  std::vector<double> stop_times_s_;
  double max_rotor_thrust_N_;
  MetricsOptions options_;
  std::vector<RotorBound> rotor_bounds_;
  SwingAccumulator alpha_, beta_, swing_;  ///< |alpha|, |beta|, sqrt(alpha^2 + beta^2)

  Metrics m_;
  std::size_t count_ = 0;
  double first_t_s_ = 0.0;
  double sum_e2_ = 0.0, sum_ey2_ = 0.0, sum_w_ = 0.0;
  bool have_previous_ = false;
  SimSample previous_;
};

}  // namespace slungsim
