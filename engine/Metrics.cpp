#include "engine/Metrics.hpp"

#include <algorithm>
#include <cmath>

namespace slungsim {
namespace {

/// Max |alpha| over samples with t in [from, to]; returns the time of the max too.
double peakBetween(const std::vector<SimSample>& s, double from_s, double to_s, double* when_s) {
  double peak = 0.0;
  for (const SimSample& x : s) {
    if (x.t_s < from_s || x.t_s > to_s) continue;
    if (std::abs(x.alpha_rad) > peak) {
      peak = std::abs(x.alpha_rad);
      if (when_s) *when_s = x.t_s;
    }
  }
  return peak;
}

/// Time from `from_s` after which |alpha| stays below the threshold within [from, to]. kNever if
/// it has not stayed below for at least `dwell_s` by the end of the window (a swing that is
/// merely crossing zero at the end of the run has not settled).
double settlingTime(const std::vector<SimSample>& s, double from_s, double to_s, double threshold,
                    double dwell_s) {
  double last_above = -1.0, last_t = from_s;
  bool any = false;
  for (const SimSample& x : s) {
    if (x.t_s < from_s || x.t_s > to_s) continue;
    any = true;
    last_t = x.t_s;
    if (std::abs(x.alpha_rad) >= threshold) last_above = x.t_s;
  }
  if (!any) return Metrics::kNever;
  if (last_above < 0) return 0.0;  // below the threshold throughout
  if (last_t - last_above < dwell_s) return Metrics::kNever;
  return last_above - from_s;
}

}  // namespace

Metrics computeMetrics(const std::vector<SimSample>& s, const std::vector<double>& stop_times_s,
                       double max_rotor_thrust_N, const MetricsOptions& opt) {
  Metrics m;
  if (s.empty()) return m;
  m.duration_s = s.back().t_s - s.front().t_s;
  double sum_a2 = 0, sum_e2 = 0, sum_w = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const SimSample& x = s[i];
    const double a = std::abs(x.alpha_rad);
    if (a > m.alpha_peak_rad) {
      m.alpha_peak_rad = a;
      m.alpha_peak_time_s = x.t_s;
    }
    sum_a2 += x.alpha_rad * x.alpha_rad;
    const double e = (x.body.p_vehicle_W - x.reference.p_W).norm();
    sum_e2 += e * e;
    m.tracking_error_max_m = std::max(m.tracking_error_max_m, e);
    const double tilt = std::acos(std::clamp(x.body.R_WB(2, 2), -1.0, 1.0));
    m.max_tilt_rad = std::max(m.max_tilt_rad, tilt);
    const double w = x.aero.wind_vehicle_W.norm();
    sum_w += w;
    m.wind_peak_m_s = std::max(m.wind_peak_m_s, w);
    // Integrals use the held inputs over the interval to the next sample.
    if (i + 1 < s.size()) {
      const double dt = s[i + 1].t_s - x.t_s;
      m.thrust_effort_N2s += x.command.thrust_N * x.command.thrust_N * dt;
      m.torque_effort_N2m2s += x.command.torque_B_Nm.squaredNorm() * dt;
      const bool saturated =
          std::any_of(x.rotor_thrust_N.begin(), x.rotor_thrust_N.end(),
                      [&](double f) { return f <= 1e-9 || f >= max_rotor_thrust_N * (1 - 1e-9); });
      if (saturated) m.thrust_saturation_time_s += dt;
    }
  }
  const double n = static_cast<double>(s.size());
  m.alpha_rms_rad = std::sqrt(sum_a2 / n);
  m.tracking_error_rms_m = std::sqrt(sum_e2 / n);
  m.wind_mean_m_s = sum_w / n;
  m.final_tracking_error_m = (s.back().body.p_vehicle_W - s.back().reference.p_W).norm();
  m.final_position_W_m = s.back().body.p_vehicle_W;
  const double t0 = s.front().t_s, t1 = s.back().t_s;
  m.alpha_settling_time_s = settlingTime(s, t0, t1, opt.settle_threshold_rad, opt.settle_dwell_s);
  m.alpha_after_peak_rad =
      peakBetween(s, m.alpha_peak_time_s + opt.after_peak_delay_s,
                  m.alpha_peak_time_s + opt.after_peak_delay_s + opt.after_peak_window_s, nullptr);
  for (size_t k = 0; k < stop_times_s.size(); ++k) {
    const double stop = stop_times_s[k];
    if (stop > t1) break;
    double window_end = stop + opt.stop_window_s;
    if (k + 1 < stop_times_s.size()) {
      // The window ends just before the next stop: that stop's swing is not this one's.
      window_end = std::min(window_end, stop_times_s[k + 1] - 1e-9);
    }
    StopResponse r;
    r.stop_time_s = stop;
    r.peak_time_s = stop;
    r.peak_alpha_rad = peakBetween(s, stop, window_end, &r.peak_time_s);
    r.alpha_after_peak_rad =
        peakBetween(s, r.peak_time_s + opt.after_peak_delay_s,
                    r.peak_time_s + opt.after_peak_delay_s + opt.after_peak_window_s, nullptr);
    r.settling_time_s =
        settlingTime(s, stop, window_end, opt.settle_threshold_rad, opt.settle_dwell_s);
    m.stops.push_back(r);
  }
  return m;
}

}  // namespace slungsim
