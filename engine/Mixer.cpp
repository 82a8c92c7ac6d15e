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
    return std::all_of(f.begin(), f.end(), [f_max](double v) { return v >= 0.0 && v <= f_max; });
  };
  const double thrust = std::isfinite(command.thrust_N) ? command.thrust_N : 0.0;
  Eigen::Vector3d torque = command.torque_B_Nm;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(torque[i])) torque[i] = 0.0;
  }
  std::array<double, 4> f = unconstrained(thrust, torque);
  if (!fits(f)) {
    // Give up yaw first: bisect on the yaw scale in [0, 1].
    Eigen::Vector3d no_yaw = torque;
    no_yaw.z() = 0.0;
    if (fits(unconstrained(thrust, no_yaw))) {
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        Eigen::Vector3d t = torque;
        t.z() *= mid;
        (fits(unconstrained(thrust, t)) ? lo : hi) = mid;
      }
      torque.z() *= lo;
    } else {
      torque.z() = 0.0;
    }
    f = unconstrained(thrust, torque);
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
