#pragma once
// Swing, tracking and effort metrics of a run, from its logged samples (streamed through
// MetricsAccumulator while the run goes, or computed afterwards from a vector of samples).

#include <limits>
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
};

/// The swing after one abrupt velocity change of the reference.
struct StopResponse {
  double stop_time_s = 0.0;
  double peak_alpha_rad = 0.0;  ///< max |alpha| in the window after the stop
  double peak_time_s = 0.0;
  double alpha_after_peak_rad = 0.0;  ///< envelope after_peak_delay_s after the peak
  double settling_time_s = 0.0;       ///< from the stop until |alpha| stays below threshold
  /// The same four for the swing magnitude sqrt(alpha^2 + beta^2) (equal to |alpha| in planar
  /// flight), over the same window.
  double peak_swing_rad = 0.0;
  double swing_peak_time_s = 0.0;
  double swing_after_peak_rad = 0.0;
  double swing_settling_time_s = 0.0;
};

struct Metrics {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double duration_s = 0.0;
  double alpha_peak_rad = 0.0;
  double alpha_peak_time_s = 0.0;
  double alpha_rms_rad = 0.0;
  double alpha_settling_time_s = 0.0;  ///< from t = 0; kNever if |alpha| never stays below
  double alpha_after_peak_rad = 0.0;   ///< envelope 1 s after the overall peak
  double tracking_error_rms_m = 0.0;   ///< |p - p_ref|, RMS over the run
  double tracking_error_max_m = 0.0;
  double final_tracking_error_m = 0.0;
  double thrust_effort_N2s = 0.0;         ///< integral of u^2 dt
  double torque_effort_N2m2s = 0.0;       ///< integral of |tau|^2 dt
  double thrust_saturation_time_s = 0.0;  ///< time with any rotor at 0 or f_max
  double max_tilt_rad = 0.0;
  double wind_mean_m_s = 0.0;  ///< mean |wind| at the vehicle
  double wind_peak_m_s = 0.0;
  // The lateral swing beta (world y-z plane) and the swing magnitude sqrt(alpha^2 + beta^2),
  // with alpha's definitions (the same threshold, dwell and windows).
  double beta_peak_rad = 0.0;
  double beta_peak_time_s = 0.0;
  double beta_rms_rad = 0.0;
  double beta_settling_time_s = 0.0;  ///< from t = 0; kNever if |beta| never stays below
  double beta_after_peak_rad = 0.0;
  double swing_peak_rad = 0.0;
  double swing_peak_time_s = 0.0;
  double swing_rms_rad = 0.0;
  double swing_settling_time_s = 0.0;
  double swing_after_peak_rad = 0.0;
  double lateral_error_rms_m = 0.0;  ///< |y - y_ref|, RMS over the run
  double lateral_error_max_m = 0.0;
  double final_lateral_error_m = 0.0;
  Eigen::Vector3d final_position_W_m = Eigen::Vector3d::Zero();
  std::vector<StopResponse> stops;
};

/// `stop_times_s`: the reference's abrupt velocity changes (ReferenceTrajectory).
Metrics computeMetrics(const std::vector<SimSample>& samples,
                       const std::vector<double>& stop_times_s, double max_rotor_thrust_N,
                       const MetricsOptions& options = {});

}  // namespace slungsim
