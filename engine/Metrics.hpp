#pragma once
// Swing, tracking and effort metrics of a run, from its logged samples (streamed through
// MetricsAccumulator while the run goes, or computed afterwards from a vector of samples).

#include <limits>
#include <optional>
#include <vector>

#include "engine/Params.hpp"
#include "engine/SimSample.hpp"

namespace slungsim {

struct MetricsOptions {
  double settle_threshold_rad = 0.05;  ///< |alpha| below this counts as settled
  double settle_dwell_s = 1.0;  ///< ... once it has stayed below for this long (> a swing period)
  double after_peak_delay_s = 1.0;   ///< "alpha 1 s after the peak" (the paper's claim)
  double after_peak_window_s = 0.5;  ///< envelope = max |alpha| over [delay, delay + window]
  double stop_window_s = 5.0;        ///< swing peak is searched this long after each stop
  /// A rotor at a bound (0 or f_max) for more than this share of the run is warned about.
  double saturation_warning_share = 0.05;
  /// A rotor commanded back to a bound (0 or f_max) within this time of leaving one "re-hits"
  /// it; this many re-hits in a row (none more than the gap off a bound) is warned about as
  /// chatter: a sustained limit cycle of the actuators, not a few hits in a transient.
  double chatter_gap_s = 0.5;
  int chatter_warning_rehits = 10;
};

/// The swing after one abrupt velocity change of the reference.
struct StopResponse {
  double stop_time_s = 0.0;
  double peak_alpha_rad = 0.0;  ///< max |alpha| in the window after the stop
  double peak_time_s = 0.0;
  /// Envelope after_peak_delay_s after the peak; empty when the run ends before that window does.
  std::optional<double> alpha_after_peak_rad;
  double settling_time_s = 0.0;  ///< from the stop until |alpha| stays below threshold
  /// The same four for the swing magnitude sqrt(alpha^2 + beta^2) (equal to |alpha| in planar
  /// flight), over the same window.
  double peak_swing_rad = 0.0;
  double swing_peak_time_s = 0.0;
  std::optional<double> swing_after_peak_rad;
  double swing_settling_time_s = 0.0;
};

struct Metrics {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double duration_s = 0.0;
  double alpha_peak_rad = 0.0;
  double alpha_peak_time_s = 0.0;
  double alpha_rms_rad = 0.0;
  double alpha_settling_time_s = 0.0;  ///< from t = 0; kNever if |alpha| never stays below
  /// Envelope 1 s after the overall peak; empty when the run ends before that window does (a
  /// value that never happened is absent, never 0).
  std::optional<double> alpha_after_peak_rad;
  double tracking_error_rms_m = 0.0;  ///< |p - p_ref|, RMS over the run
  double tracking_error_max_m = 0.0;
  double final_tracking_error_m = 0.0;
  double thrust_effort_N2s = 0.0;         ///< integral of u^2 dt
  double torque_effort_N2m2s = 0.0;       ///< integral of |tau|^2 dt
  double thrust_saturation_time_s = 0.0;  ///< time with any rotor's actual force at 0 or f_max
  // The warnings read the mixer's rotor commands, which sit exactly at a bound when saturated;
  // the actual forces only approach it through the motor lag.
  double command_saturation_time_s = 0.0;       ///< time with any rotor commanded to a bound
  double command_saturation_share = 0.0;        ///< ... as a share of the run (0 to 1)
  std::vector<double> rotor_saturation_time_s;  ///< per rotor, time commanded to 0 or f_max
  std::vector<int> rotor_bound_rehits;          ///< per rotor, returns to a bound within the gap
  std::vector<int> rotor_longest_rehit_run;     ///< per rotor, most re-hits in a row
  bool saturation_warning = false;     ///< command_saturation_share > saturation_warning_share
  std::vector<int> chattering_rotors;  ///< 1-based, >= chatter_warning_rehits re-hits in a row
  double max_tilt_rad = 0.0;
  double wind_mean_m_s = 0.0;  ///< mean |wind| at the vehicle
  double wind_peak_m_s = 0.0;
  // The lateral swing beta (world y-z plane) and the swing magnitude sqrt(alpha^2 + beta^2),
  // with alpha's definitions (the same threshold, dwell and windows).
  double beta_peak_rad = 0.0;
  double beta_peak_time_s = 0.0;
  double beta_rms_rad = 0.0;
  double beta_settling_time_s = 0.0;  ///< from t = 0; kNever if |beta| never stays below
  std::optional<double> beta_after_peak_rad;
  double swing_peak_rad = 0.0;
  double swing_peak_time_s = 0.0;
  double swing_rms_rad = 0.0;
  double swing_settling_time_s = 0.0;
  std::optional<double> swing_after_peak_rad;
  double lateral_error_rms_m = 0.0;  ///< |y - y_ref|, RMS over the run
  double lateral_error_max_m = 0.0;
  double final_lateral_error_m = 0.0;
  Eigen::Vector3d final_position_W_m = Eigen::Vector3d::Zero();
  std::vector<StopResponse> stops;
  MetricsOptions options;  ///< the definitions (thresholds, windows) these were computed with
};

/// `stop_times_s`: the reference's abrupt velocity changes (ReferenceTrajectory).
Metrics computeMetrics(const std::vector<SimSample>& samples,
                       const std::vector<double>& stop_times_s, double max_rotor_thrust_N,
                       const MetricsOptions& options = {});

}  // namespace slungsim
