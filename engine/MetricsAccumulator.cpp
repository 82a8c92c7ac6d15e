#include "engine/MetricsAccumulator.hpp"

#include <algorithm>
#include <cmath>

namespace slungsim {

MetricsAccumulator::MetricsAccumulator(std::vector<double> stop_times_s, double max_rotor_thrust_N,
                                       const MetricsOptions& options)
    : options_(options), max_rotor_thrust_N_(max_rotor_thrust_N) {
  stops_.resize(stop_times_s.size());
  for (size_t k = 0; k < stop_times_s.size(); ++k) {
    StopState& s = stops_[k];
    s.response.stop_time_s = s.response.peak_time_s = stop_times_s[k];
    s.window_end_s = stop_times_s[k] + options_.stop_window_s;
    if (k + 1 < stop_times_s.size()) {
      // The window ends just before the next stop: that stop's swing is not this one's.
      s.window_end_s = std::min(s.window_end_s, stop_times_s[k + 1] - 1e-9);
    }
  }
}

void MetricsAccumulator::addToSettling(Settling& s, double t_s, double abs_alpha_rad) const {
  s.any = true;
  s.last_t_s = t_s;
  if (abs_alpha_rad >= options_.settle_threshold_rad) s.last_above_s = t_s;
}

/// Time from `from_s` after which |alpha| stays below the threshold. kNever if it has not stayed
/// below for at least the dwell by the end of the window (a swing merely crossing zero at the
/// end of the run has not settled).
double MetricsAccumulator::settlingTime(const Settling& s, double from_s) const {
  if (!s.any) return Metrics::kNever;
  if (s.last_above_s < 0) return 0.0;  // below the threshold throughout
  if (s.last_t_s - s.last_above_s < options_.settle_dwell_s) return Metrics::kNever;
  return s.last_above_s - from_s;
}

void MetricsAccumulator::addToStop(StopState& stop, double t_s, double abs_alpha_rad) const {
  StopResponse& r = stop.response;
  if (t_s >= r.stop_time_s && t_s <= stop.window_end_s) {
    if (abs_alpha_rad > r.peak_alpha_rad) {
      r.peak_alpha_rad = abs_alpha_rad;
      r.peak_time_s = t_s;
      // A new peak: the "after the peak" window starts later, and only later samples count.
      stop.after_peak = {r.peak_time_s + options_.after_peak_delay_s,
                         r.peak_time_s + options_.after_peak_delay_s + options_.after_peak_window_s,
                         0.0};
    }
    addToSettling(stop.settling, t_s, abs_alpha_rad);
  }
  if (stop.after_peak.to_s < stop.after_peak.from_s) {
    // No sample in the stop window yet: the window after the (initial) peak time.
    stop.after_peak = {r.peak_time_s + options_.after_peak_delay_s,
                       r.peak_time_s + options_.after_peak_delay_s + options_.after_peak_window_s,
                       0.0};
  }
  stop.after_peak.add(t_s, abs_alpha_rad);
}

void MetricsAccumulator::integrateEfforts(const SimSample& x, double dt) {
  // Integrals use the held inputs over the interval to the next sample.
  m_.thrust_effort_N2s += x.command.thrust_N * x.command.thrust_N * dt;
  m_.torque_effort_N2m2s += x.command.torque_B_Nm.squaredNorm() * dt;
  const bool saturated =
      std::any_of(x.rotor_thrust_N.begin(), x.rotor_thrust_N.end(),
                  [&](double f) { return f <= 1e-9 || f >= max_rotor_thrust_N_ * (1 - 1e-9); });
  if (saturated) m_.thrust_saturation_time_s += dt;
}

void MetricsAccumulator::add(const SimSample& x) {
  if (count_ == 0) first_t_s_ = x.t_s;
  if (have_previous_) integrateEfforts(previous_, x.t_s - previous_.t_s);
  ++count_;
  const double a = std::abs(x.alpha_rad);
  if (a > m_.alpha_peak_rad) {
    m_.alpha_peak_rad = a;
    m_.alpha_peak_time_s = x.t_s;
    const double from = m_.alpha_peak_time_s + options_.after_peak_delay_s;
    after_overall_peak_ = {from, from + options_.after_peak_window_s, 0.0};
  }
  after_overall_peak_.add(x.t_s, a);
  addToSettling(overall_settling_, x.t_s, a);
  sum_a2_ += x.alpha_rad * x.alpha_rad;
  const double e = (x.body.p_vehicle_W - x.reference.p_W).norm();
  sum_e2_ += e * e;
  m_.tracking_error_max_m = std::max(m_.tracking_error_max_m, e);
  m_.final_tracking_error_m = e;
  m_.final_position_W_m = x.body.p_vehicle_W;
  const double tilt = std::acos(std::clamp(x.body.R_WB(2, 2), -1.0, 1.0));
  m_.max_tilt_rad = std::max(m_.max_tilt_rad, tilt);
  const double w = x.aero.wind_vehicle_W.norm();
  sum_w_ += w;
  m_.wind_peak_m_s = std::max(m_.wind_peak_m_s, w);

  // Stops whose windows (and the window after their peak) lie before t can no longer change.
  while (first_open_stop_ < stops_.size()) {
    const StopState& s = stops_[first_open_stop_];
    const double latest =
        std::max(s.window_end_s, s.response.stop_time_s + options_.stop_window_s) +
        options_.after_peak_delay_s + options_.after_peak_window_s;
    if (latest >= x.t_s) break;
    ++first_open_stop_;
  }
  for (size_t k = first_open_stop_; k < stops_.size() && stops_[k].response.stop_time_s <= x.t_s;
       ++k) {
    addToStop(stops_[k], x.t_s, a);
  }
  previous_ = x;
  have_previous_ = true;
}

Metrics MetricsAccumulator::result() const {
  Metrics m = m_;
  if (count_ == 0) return Metrics{};
  const double n = static_cast<double>(count_);
  const double t1 = previous_.t_s;
  m.duration_s = t1 - first_t_s_;
  m.alpha_rms_rad = std::sqrt(sum_a2_ / n);
  m.tracking_error_rms_m = std::sqrt(sum_e2_ / n);
  m.wind_mean_m_s = sum_w_ / n;
  m.alpha_settling_time_s = settlingTime(overall_settling_, first_t_s_);
  m.alpha_after_peak_rad = after_overall_peak_.peak_rad;
  if (after_overall_peak_.to_s < after_overall_peak_.from_s) {
    m.alpha_after_peak_rad = 0.0;
  }
  for (const StopState& s : stops_) {
    if (s.response.stop_time_s > t1) break;
    StopResponse r = s.response;
    r.alpha_after_peak_rad = s.after_peak.peak_rad;
    r.settling_time_s = settlingTime(s.settling, r.stop_time_s);
    m.stops.push_back(r);
  }
  return m;
}

}  // namespace slungsim
