#include "engine/Mixer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slungsim {

Mixer::Mixer(const RotorParams& rotors) : rotors_(rotors) {
  if (!(rotors.arm_length_m > 0))
    throw std::invalid_argument("vehicle.rotors.arm_length_m must be > 0");
  if (!(rotors.max_thrust_N > 0))
    throw std::invalid_argument("vehicle.rotors.max_thrust_N must be > 0");
  if (!(rotors.yaw_moment_per_thrust_m > 0)) {
    throw std::invalid_argument("vehicle.rotors.yaw_moment_per_thrust_m must be > 0");
  }
}

std::array<Eigen::Vector3d, 4> Mixer::rotorPositions_B(double d) {
  return {Eigen::Vector3d(0, d, 0), Eigen::Vector3d(0, -d, 0), Eigen::Vector3d(-d, 0, 0),
          Eigen::Vector3d(d, 0, 0)};
}

std::array<double, 4> Mixer::unconstrained(double u, const Eigen::Vector3d& tau) const {
  const double d = rotors_.arm_length_m, k = rotors_.yaw_moment_per_thrust_m;
  const double pair_y = 0.5 * (u + tau.z() / k);  // f1 + f2
  const double pair_x = 0.5 * (u - tau.z() / k);  // f3 + f4
  return {0.5 * (pair_y + tau.x() / d), 0.5 * (pair_y - tau.x() / d), 0.5 * (pair_x + tau.y() / d),
          0.5 * (pair_x - tau.y() / d)};
}

std::array<double, 4> Mixer::rotorForces_N(const Command& command) const {
  const double f_max = rotors_.max_thrust_N;
  auto fits = [f_max](const std::array<double, 4>& f) {
    return std::all_of(f.begin(), f.end(),
                       [f_max](double v) { return v >= -1e-12 && v <= f_max * (1 + 1e-12); });
  };
  // Largest s in [0, 1] for which make(s) fits, by bisection (make(0) must fit).
  auto largestFittingScale = [&](auto make) {
    if (fits(make(1.0))) return 1.0;
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (fits(make(mid)) ? lo : hi) = mid;
    }
    return lo;
  };
  double thrust = std::isfinite(command.thrust_N) ? command.thrust_N : 0.0;
  Eigen::Vector3d torque = command.torque_B_Nm;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(torque[i])) torque[i] = 0.0;
  }
  std::array<double, 4> f = unconstrained(thrust, torque);
  if (fits(f)) return f;
  // 1. Thrust itself must be feasible.
  thrust = std::clamp(thrust, 0.0, 4.0 * f_max);
  // 2. Keep thrust, roll and pitch if possible; give up yaw first.
  const Eigen::Vector3d roll_pitch(torque.x(), torque.y(), 0.0);
  if (fits(unconstrained(thrust, roll_pitch))) {
    const double yaw_scale = largestFittingScale([&](double s) {
      return unconstrained(thrust, Eigen::Vector3d(torque.x(), torque.y(), s * torque.z()));
    });
    f = unconstrained(thrust, Eigen::Vector3d(torque.x(), torque.y(), yaw_scale * torque.z()));
  } else {
    // 3. Scale roll and pitch together (their direction is kept), yaw off.
    const double scale =
        largestFittingScale([&](double s) { return unconstrained(thrust, s * roll_pitch); });
    f = unconstrained(thrust, scale * roll_pitch);
  }
  for (double& v : f) v = std::clamp(v, 0.0, f_max);
  return f;
}

Command Mixer::wrench(const std::array<double, 4>& f) const {
  const double d = rotors_.arm_length_m, k = rotors_.yaw_moment_per_thrust_m;
  Command c;
  c.thrust_N = f[0] + f[1] + f[2] + f[3];
  c.torque_B_Nm = {(f[0] - f[1]) * d, (f[2] - f[3]) * d, k * (f[0] + f[1] - f[2] - f[3])};
  return c;
}

}  // namespace slungsim
