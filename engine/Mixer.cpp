#include "engine/Mixer.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {
namespace {

/// cos/sin with the residues of multiples of pi/2 removed, so arms on the axes are exact.
double snapped(double v) {
  return std::abs(v) < 1e-12 ? 0.0 : v;
}

void validate(const RotorParams& r) {
  if (!(r.arm_length_m > 0)) throw std::invalid_argument("RotorParams::arm_length_m must be > 0");
  if (!(r.max_thrust_N > 0)) throw std::invalid_argument("RotorParams::max_thrust_N must be > 0");
  if (!(r.yaw_moment_per_thrust_m > 0)) {
    throw std::invalid_argument("RotorParams::yaw_moment_per_thrust_m must be > 0");
  }
  for (std::size_t i = 0; i < r.arms.size(); ++i) {
    const RotorArm& a = r.arms[i];
    const std::string key = "RotorParams::arms[" + std::to_string(i) + "]";
    if (!std::isfinite(a.angle_rad)) throw std::invalid_argument(key + ".angle must be finite");
    if (!(a.length_m >= 0) || !std::isfinite(a.length_m)) {
      throw std::invalid_argument(key + ".length_m must be >= 0 (0 = arm_length_m)");
    }
    if (a.spin != 1 && a.spin != -1) throw std::invalid_argument(key + ".spin must be +1 or -1");
    if (!a.thrust_axis_B.allFinite() || std::abs(a.thrust_axis_B.norm() - 1.0) > 1e-9 ||
        !(a.thrust_axis_B.z() > 0)) {
      throw std::invalid_argument(key + ".thrust_axis must be a unit vector with z > 0");
    }
  }
}

bool isPlus(const std::array<RotorGeometry, kRotorCount>& g, double d) {
  const std::array<Eigen::Vector3d, 4> plus{Eigen::Vector3d(0, d, 0), Eigen::Vector3d(0, -d, 0),
                                            Eigen::Vector3d(-d, 0, 0), Eigen::Vector3d(d, 0, 0)};
  const std::array<int, 4> spins{-1, -1, +1, +1};
  for (int i = 0; i < kRotorCount; ++i) {
    if (g[i].position_B_m != plus[i] || g[i].thrust_axis_B != Eigen::Vector3d::UnitZ() ||
        g[i].spin != spins[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::array<RotorGeometry, kRotorCount> rotorGeometry(const RotorParams& rotors) {
  std::array<RotorGeometry, kRotorCount> g;
  for (int i = 0; i < kRotorCount; ++i) {
    const RotorArm& a = rotors.arms[i];
    const double length = a.length_m > 0 ? a.length_m : rotors.arm_length_m;
    g[i].position_B_m = {length * snapped(std::cos(a.angle_rad)),
                         length * snapped(std::sin(a.angle_rad)), 0.0};
    g[i].thrust_axis_B = a.thrust_axis_B;
    g[i].spin = a.spin;
  }
  return g;
}

Mixer::Mixer(const RotorParams& rotors) : rotors_(rotors) {
  validate(rotors);
  geometry_ = rotorGeometry(rotors);
  const double k = rotors.yaw_moment_per_thrust_m;
  double vertical = 0.0;
  for (int i = 0; i < kRotorCount; ++i) {
    const RotorGeometry& r = geometry_[i];
    effectiveness_(0, i) = r.thrust_axis_B.z();
    effectiveness_.block<3, 1>(1, i) =
        r.position_B_m.cross(r.thrust_axis_B) - r.spin * k * r.thrust_axis_B;
    vertical += r.thrust_axis_B.z();
  }
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(effectiveness_);
  const auto& sigma = svd.singularValues();
  if (!(sigma(3) > 1e-9 * sigma(0))) {
    throw std::invalid_argument(
        "the rotor layout (RotorParams::arms) cannot produce thrust, roll, pitch and yaw "
        "independently (its effectiveness matrix is singular)");
  }
  allocation_ = effectiveness_.inverse();
  max_total_thrust_N_ = vertical * rotors.max_thrust_N;
  for (int axis = 0; axis < 3; ++axis) {
    double positive = 0.0, negative = 0.0;
    for (int i = 0; i < kRotorCount; ++i) {
      const double e = effectiveness_(1 + axis, i);
      positive += std::max(0.0, e);
      negative += std::max(0.0, -e);
    }
    torque_arm_B_m_[axis] = std::min(positive, negative);
  }
  plus_ = isPlus(geometry_, rotors.arm_length_m);
}

RotorValues Mixer::unconstrained(double u, const Eigen::Vector3d& tau) const {
  if (plus_) {  // E^-1 of the "+" layout in closed form (the paper's map, inverted)
    const double d = rotors_.arm_length_m, k = rotors_.yaw_moment_per_thrust_m;
    const double pair_y = 0.5 * (u + tau.z() / k);  // f1 + f2
    const double pair_x = 0.5 * (u - tau.z() / k);  // f3 + f4
    return {0.5 * (pair_y + tau.x() / d), 0.5 * (pair_y - tau.x() / d),
            0.5 * (pair_x + tau.y() / d), 0.5 * (pair_x - tau.y() / d)};
  }
  const Eigen::Vector4d f = allocation_ * Eigen::Vector4d(u, tau.x(), tau.y(), tau.z());
  return {f[0], f[1], f[2], f[3]};
}

RotorValues Mixer::rotorForces_N(const Command& command) const {
  const double f_max = rotors_.max_thrust_N;
  auto fits = [f_max](const RotorValues& f) {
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
  RotorValues f = unconstrained(thrust, torque);
  if (fits(f)) return f;
  // 1. Thrust itself must be feasible.
  thrust = std::clamp(thrust, 0.0, max_total_thrust_N_);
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

Command Mixer::wrench(const RotorValues& f) const {
  Command c;
  if (plus_) {
    const double d = rotors_.arm_length_m, k = rotors_.yaw_moment_per_thrust_m;
    c.thrust_N = f[0] + f[1] + f[2] + f[3];
    c.torque_B_Nm = {(f[0] - f[1]) * d, (f[2] - f[3]) * d, k * (f[0] + f[1] - f[2] - f[3])};
    return c;
  }
  const Eigen::Vector4d w = effectiveness_ * Eigen::Vector4d(f[0], f[1], f[2], f[3]);
  c.thrust_N = w[0];
  c.torque_B_Nm = w.tail<3>();
  return c;
}

}  // namespace slungsim
