#pragma once
// Mixer for the paper's "+" layout (Section 2.1): rotor 1 at +y, 2 at -y, 3 at -x, 4 at +x
// (body frame, arm d). With f_i the rotor forces along +z_B:
//   u = f1+f2+f3+f4,  tau_roll = (f1 - f2) d,  tau_pitch = (f3 - f4) d,
//   tau_yaw = k_yaw (f1 + f2 - f3 - f4)   (rotors 1,2 spin clockwise seen from above, 3,4 counter-
//   clockwise; the reaction torque per unit force is k_yaw = RotorParams::yaw_moment_per_thrust_m).
// Saturation to [0, f_max]: the thrust is clamped to [0, 4 f_max]; then yaw authority is given
// up first (scaled down until the forces fit); if roll and pitch alone still do not fit, they
// are scaled down together, so the torque keeps its direction and the thrust is kept. The mixer is
// part of the vehicle, not of the controller.

#include <Eigen/Core>
#include <array>

#include "controllers/Controller.hpp"
#include "engine/Params.hpp"

namespace slungsim {

class Mixer {
 public:
  explicit Mixer(const RotorParams& rotors);

  /// Rotor forces [N] realising the command as closely as the limits allow.
  std::array<double, 4> rotorForces_N(const Command& command) const;
  /// Thrust and body torques produced by the given rotor forces (the exact forward map).
  Command wrench(const std::array<double, 4>& rotor_forces_N) const;
  /// Rotor positions in the body frame (relative to the CoM).
  static std::array<Eigen::Vector3d, 4> rotorPositions_B(double arm_length_m);
  /// Spin direction of each rotor seen from above: +1 counter-clockwise, -1 clockwise.
  static constexpr std::array<int, 4> kSpinDirection{-1, -1, +1, +1};

 private:
  std::array<double, 4> unconstrained(double thrust_N, const Eigen::Vector3d& torque_B_Nm) const;
  RotorParams rotors_;
};

}  // namespace slungsim
