#include "worlds/References.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slungsim {

SetpointReference::SetpointReference(const Eigen::Vector3d& p_W_m, double yaw_rad) {
  reference_.p_W = p_W_m;
  reference_.yaw_rad = yaw_rad;
}

Reference SetpointReference::at(double) const {
  return reference_;
}

ConstantVelocityReference::ConstantVelocityReference(const Eigen::Vector3d& start_W_m,
                                                     const Eigen::Vector3d& v_W_m_s, double start_s,
                                                     double duration_s, double yaw_rad)
    : start_W_m_(start_W_m),
      v_W_m_s_(v_W_m_s),
      start_s_(start_s),
      duration_s_(duration_s),
      yaw_rad_(yaw_rad) {
  if (!(start_s >= 0) || !std::isfinite(start_s)) {
    throw std::invalid_argument("reference.start_s must be finite and >= 0");
  }
  if (!(duration_s > 0)) throw std::invalid_argument("reference.duration_s must be > 0");
}

Reference ConstantVelocityReference::at(double t_s) const {
  Reference r;
  r.yaw_rad = yaw_rad_;
  const double moving_s = std::clamp(t_s - start_s_, 0.0, duration_s_);
  r.p_W = start_W_m_ + v_W_m_s_ * moving_s;
  const bool moving = t_s >= start_s_ && t_s < start_s_ + duration_s_;
  r.v_W = moving ? v_W_m_s_ : Eigen::Vector3d::Zero();
  return r;
}

std::vector<double> ConstantVelocityReference::abruptChangeTimes_s(double until_s,
                                                                   double min_spacing_s) const {
  checkHorizon(until_s, min_spacing_s);
  const double stop_s = start_s_ + duration_s_;
  if (!(stop_s <= until_s)) return {};  // never stops (infinite duration) or after the horizon
  return {stop_s};
}

SawtoothVelocityReference::SawtoothVelocityReference(const Eigen::Vector3d& start_W_m,
                                                     const Eigen::Vector3d& direction_W,
                                                     double v_max_m_s, double ramp_s, double hold_s,
                                                     int cycles, double start_s, double yaw_rad)
    : start_W_m_(start_W_m),
      v_max_m_s_(v_max_m_s),
      ramp_s_(ramp_s),
      hold_s_(hold_s),
      cycles_(cycles),
      start_s_(start_s),
      yaw_rad_(yaw_rad) {
  if (!(direction_W.norm() > 0)) throw std::invalid_argument("reference.direction must be nonzero");
  if (!std::isfinite(v_max_m_s)) throw std::invalid_argument("reference.v_max_m_s must be finite");
  if (!(ramp_s > 0) || !std::isfinite(ramp_s)) {
    throw std::invalid_argument("reference.ramp_s must be finite and > 0");
  }
  if (!(hold_s >= 0) || !std::isfinite(hold_s)) {
    throw std::invalid_argument("reference.hold_s must be finite and >= 0");
  }
  if (cycles < 1) throw std::invalid_argument("reference.cycles must be >= 1");
  if (!(start_s >= 0) || !std::isfinite(start_s)) {
    throw std::invalid_argument("reference.start_s must be finite and >= 0");
  }
  direction_W_ = direction_W.normalized();
}

Reference SawtoothVelocityReference::at(double t_s) const {
  Reference r;
  r.yaw_rad = yaw_rad_;
  const double ramp_distance_m = 0.5 * v_max_m_s_ * ramp_s_;
  const double period_s = ramp_s_ + hold_s_;
  double along_m = 0.0, speed = 0.0, accel = 0.0;
  const double tau = t_s - start_s_;
  if (tau > 0) {
    const double cycle = std::floor(tau / period_s);
    if (cycle >= cycles_) {
      along_m = cycles_ * ramp_distance_m;
    } else {
      const double in_cycle_s = tau - cycle * period_s;
      along_m = cycle * ramp_distance_m;
      if (in_cycle_s < ramp_s_) {
        accel = v_max_m_s_ / ramp_s_;
        speed = accel * in_cycle_s;
        along_m += 0.5 * accel * in_cycle_s * in_cycle_s;
      } else {
        along_m += ramp_distance_m;
      }
    }
  }
  r.p_W = start_W_m_ + direction_W_ * along_m;
  r.v_W = direction_W_ * speed;
  r.a_W = direction_W_ * accel;
  return r;
}

std::vector<double> SawtoothVelocityReference::abruptChangeTimes_s(double until_s,
                                                                   double min_spacing_s) const {
  checkHorizon(until_s, min_spacing_s);
  const double period_s = ramp_s_ + hold_s_;
  const double first_s = start_s_ + ramp_s_;
  if (!(first_s <= until_s)) return {};
  // Cycle indices in double (exact below 2^53): the last cycle stopping within the horizon, and a
  // stride so that kept stops are at least min_spacing_s apart. Count <= horizon / spacing + 1.
  const double last =
      std::min(static_cast<double>(cycles_) - 1.0, std::floor((until_s - first_s) / period_s));
  const double stride = std::max(1.0, std::ceil(min_spacing_s / period_s));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(std::floor(last / stride)) + 1);
  for (double k = 0; k <= last; k += stride) {
    const double t_s = start_s_ + k * period_s + ramp_s_;  // as before: start + k (r + h) + r
    if (t_s > until_s) break;
    times.push_back(t_s);
  }
  return times;
}

}  // namespace slungsim
