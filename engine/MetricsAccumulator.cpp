#include "engine/MetricsAccumulator.hpp"

#include <algorithm>
#include <cmath>

namespace slungsim {

MetricsAccumulator::MetricsAccumulator(std::vector<double> stop_times_s, double max_rotor_thrust_N,
                                       const MetricsOptions& options)
    : stop_times_s_(std::move(stop_times_s)),
      max_rotor_thrust_N_(max_rotor_thrust_N),
      options_(options),
      alpha_(stop_times_s_, options),
      beta_(stop_times_s_, options),
      swing_(stop_times_s_, options) {}

namespace {

/// -1 at zero thrust, +1 at f_max, 0 in between.
int boundOf(double f_N, double max_N) {
  if (f_N <= 1e-9) return -1;
  if (f_N >= max_N * (1 - 1e-9)) return 1;
  return 0;
}

}  // namespace

void MetricsAccumulator::integrateEfforts(const SimSample& x, double dt) {
  // Integrals use the held inputs over the interval to the next sample.
  m_.thrust_effort_N2s +=
      x.vehicles.front().command.thrust_N * x.vehicles.front().command.thrust_N * dt;
  m_.torque_effort_N2m2s += x.vehicles.front().command.torque_B_Nm.squaredNorm() * dt;
  const bool saturated = std::any_of(
      x.vehicles.front().rotor_thrust_N.begin(), x.vehicles.front().rotor_thrust_N.end(),
      [&](double f) { return boundOf(f, max_rotor_thrust_N_) != 0; });
  if (saturated) m_.thrust_saturation_time_s += dt;
  bool any = false;
  for (std::size_t i = 0; i < x.vehicles.front().rotor_command_N.size(); ++i) {
    if (boundOf(x.vehicles.front().rotor_command_N[i], max_rotor_thrust_N_) == 0) continue;
    any = true;
    m_.rotor_saturation_time_s[i] += dt;
  }
  if (any) m_.command_saturation_time_s += dt;
}

void MetricsAccumulator::addRotorBounds(const SimSample& x) {
  for (std::size_t i = 0; i < x.vehicles.front().rotor_command_N.size(); ++i) {
    const bool at_bound = boundOf(x.vehicles.front().rotor_command_N[i], max_rotor_thrust_N_) != 0;
    RotorBound& r = rotor_bounds_[i];
    if (at_bound && !r.at_bound && r.has_left) {
      if (x.t_s - r.left_t_s <= options_.chatter_gap_s) {
        ++m_.rotor_bound_rehits[i];
        m_.rotor_longest_rehit_run[i] = std::max(m_.rotor_longest_rehit_run[i], ++r.run);
      } else {
        r.run = 0;
      }
    }
    if (!at_bound && r.at_bound) {
      r.has_left = true;
      r.left_t_s = x.t_s;
    }
    r.at_bound = at_bound;
  }
}

void MetricsAccumulator::add(const SimSample& x) {
  if (count_ == 0) {
    first_t_s_ = x.t_s;
    rotor_bounds_.assign(x.vehicles.front().rotor_command_N.size(), RotorBound{});
    m_.rotor_saturation_time_s.assign(x.vehicles.front().rotor_command_N.size(), 0.0);
    m_.rotor_bound_rehits.assign(x.vehicles.front().rotor_command_N.size(), 0);
    m_.rotor_longest_rehit_run.assign(x.vehicles.front().rotor_command_N.size(), 0);
  }
  addRotorBounds(x);
  if (have_previous_) integrateEfforts(previous_, x.t_s - previous_.t_s);
  ++count_;
  alpha_.add(x.t_s, std::abs(x.vehicles.front().alpha_rad));
  beta_.add(x.t_s, std::abs(x.vehicles.front().beta_rad));
  swing_.add(x.t_s, std::sqrt(x.vehicles.front().alpha_rad * x.vehicles.front().alpha_rad +
                              x.vehicles.front().beta_rad * x.vehicles.front().beta_rad));
  const double e = (x.body.vehicles.front().p_W - x.vehicles.front().reference.p_W).norm();
  sum_e2_ += e * e;
  m_.tracking_error_max_m = std::max(m_.tracking_error_max_m, e);
  m_.final_tracking_error_m = e;
  const double ey =
      std::abs(x.body.vehicles.front().p_W.y() - x.vehicles.front().reference.p_W.y());
  sum_ey2_ += ey * ey;
  m_.lateral_error_max_m = std::max(m_.lateral_error_max_m, ey);
  m_.final_lateral_error_m = ey;
  m_.final_position_W_m = x.body.vehicles.front().p_W;
  const double tilt = std::acos(std::clamp(x.body.vehicles.front().R_WB(2, 2), -1.0, 1.0));
  m_.max_tilt_rad = std::max(m_.max_tilt_rad, tilt);
  const double w = x.aero.vehicles.front().wind_W.norm();
  sum_w_ += w;
  m_.wind_peak_m_s = std::max(m_.wind_peak_m_s, w);
  previous_ = x;
  have_previous_ = true;
}

Metrics MetricsAccumulator::result() const {
  if (count_ == 0) {
    Metrics empty;
    empty.options = options_;
    return empty;
  }
  Metrics m = m_;
  m.options = options_;
  const double n = static_cast<double>(count_);
  const double t1 = previous_.t_s;
  m.duration_s = t1 - first_t_s_;
  const SwingResponse a = alpha_.overall(), b = beta_.overall(), s = swing_.overall();
  m.alpha_peak_rad = a.peak_rad;
  m.alpha_peak_time_s = a.peak_time_s;
  m.alpha_rms_rad = alpha_.rms();
  m.alpha_settling_time_s = a.settling_time_s;
  m.alpha_after_peak_rad = a.after_peak_rad;
  m.beta_peak_rad = b.peak_rad;
  m.beta_peak_time_s = b.peak_time_s;
  m.beta_rms_rad = beta_.rms();
  m.beta_settling_time_s = b.settling_time_s;
  m.beta_after_peak_rad = b.after_peak_rad;
  m.swing_peak_rad = s.peak_rad;
  m.swing_peak_time_s = s.peak_time_s;
  m.swing_rms_rad = swing_.rms();
  m.swing_settling_time_s = s.settling_time_s;
  m.swing_after_peak_rad = s.after_peak_rad;
  m.tracking_error_rms_m = std::sqrt(sum_e2_ / n);
  m.lateral_error_rms_m = std::sqrt(sum_ey2_ / n);
  m.wind_mean_m_s = sum_w_ / n;
  m.command_saturation_share = m.duration_s > 0 ? m.command_saturation_time_s / m.duration_s : 0.0;
  m.saturation_warning = m.command_saturation_share > options_.saturation_warning_share;
  for (std::size_t i = 0; i < m.rotor_longest_rehit_run.size(); ++i) {
    if (m.rotor_longest_rehit_run[i] >= options_.chatter_warning_rehits) {
      m.chattering_rotors.push_back(static_cast<int>(i + 1));
    }
  }
  for (std::size_t k = 0; k < stop_times_s_.size() && stop_times_s_[k] <= t1; ++k) {
    const SwingResponse sa = alpha_.stop(k), ss = swing_.stop(k);
    StopResponse r;
    r.stop_time_s = stop_times_s_[k];
    r.peak_alpha_rad = sa.peak_rad;
    r.peak_time_s = sa.peak_time_s;
    r.alpha_after_peak_rad = sa.after_peak_rad;
    r.settling_time_s = sa.settling_time_s;
    r.peak_swing_rad = ss.peak_rad;
    r.swing_peak_time_s = ss.peak_time_s;
    r.swing_after_peak_rad = ss.after_peak_rad;
    r.swing_settling_time_s = ss.settling_time_s;
    m.stops.push_back(r);
  }
  return m;
}

}  // namespace slungsim
