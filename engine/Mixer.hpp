#pragma once
// Control allocation for a four-rotor layout (engine/Rotors.hpp) given as data (RotorParams::arms).
// Rotor i at r_i (body frame, relative to the CoM) pushes with f_i along the unit axis n_i and,
// spinning with s_i = +1 (counter-clockwise seen from above) or -1, reacts on the body with -s_i k
// f_i n_i (k = RotorParams::yaw_moment_per_thrust_m). The effectiveness matrix E maps the four
// forces to the command (u = thrust along z_B, tau_B):
//   column i of E = [ n_i.z ; r_i x n_i - s_i k n_i ].
// The allocation is its exact inverse E^-1, computed once. For the paper's "+" layout (rotor 1 at
// +y, 2 at -y, 3 at -x, 4 at +x, arm d) E^-1 is applied in its closed form, bit-identical to the
// mixer before layouts became data:
//   u = f1+f2+f3+f4,  tau_roll = (f1 - f2) d,  tau_pitch = (f3 - f4) d,  tau_yaw = k (f1+f2-f3-f4).
// Saturation to [0, f_max]: the thrust is clamped to [0, f_max sum n_i.z]; then yaw authority is
// given up first (scaled down until the forces fit); if roll and pitch alone still do not fit,
// they are scaled down together, so the torque keeps its direction and the thrust is kept. The
// mixer is part of the vehicle, not of the controller.

#include <Eigen/Core>
#include <array>

#include "controllers/Controller.hpp"
#include "engine/Params.hpp"

namespace slungsim {

/// One rotor in body coordinates, as the physics applies it.
struct RotorGeometry {
  Eigen::Vector3d position_B_m = Eigen::Vector3d::Zero();    ///< hub relative to the CoM
  Eigen::Vector3d thrust_axis_B = Eigen::Vector3d::UnitZ();  ///< unit direction of the force
  int spin = +1;  ///< +1 counter-clockwise seen from above, -1 clockwise
};

/// The four rotors of a layout. Positions on the body axes are exact (no cos(pi/2) residue), so
/// the "+" layout is exactly (0, d, 0), (0, -d, 0), (-d, 0, 0), (d, 0, 0).
std::array<RotorGeometry, kRotorCount> rotorGeometry(const RotorParams& rotors);

class Mixer {
 public:
  /// Throws std::invalid_argument naming the key for non-physical rotor parameters or a layout
  /// whose effectiveness matrix is singular (it cannot produce thrust, roll, pitch and yaw
  /// independently).
  explicit Mixer(const RotorParams& rotors);

  /// Rotor forces [N] realising the command as closely as the limits allow.
  RotorValues rotorForces_N(const Command& command) const;
  /// Thrust and body torques produced by the given rotor forces (the exact forward map, E f).
  Command wrench(const RotorValues& rotor_forces_N) const;
  /// Rows: thrust along z_B, tau_roll, tau_pitch, tau_yaw; column i: rotor i.
  const Eigen::Matrix4d& effectiveness() const { return effectiveness_; }
  /// E^-1.
  const Eigen::Matrix4d& allocation() const { return allocation_; }
  const std::array<RotorGeometry, kRotorCount>& rotors() const { return geometry_; }
  /// The largest collective thrust the layout gives: f_max times the sum of the axes' z_B parts
  /// (4 f_max for four upright rotors).
  double maxThrust_N() const { return max_total_thrust_N_; }
  /// Per body axis (roll, pitch, yaw), the torque one unit of rotor force can give in either
  /// direction at most: the smaller of the sums of the positive and of the negative entries of
  /// that row of E [m] (for the "+" layout d, d and 2k; for the "x" 2 d sin 45 deg each).
  const Eigen::Vector3d& torqueArm_B_m() const { return torque_arm_B_m_; }
  /// The layout's torque authority about each axis alone (the others zero): f_max times the arm.
  Eigen::Vector3d maxTorque_B_Nm() const { return rotors_.max_thrust_N * torque_arm_B_m_; }
  /// True when the layout is the paper's "+" (the closed-form allocation is used).
  bool isPlusLayout() const { return plus_; }

 private:
  RotorValues unconstrained(double thrust_N, const Eigen::Vector3d& torque_B_Nm) const;
  RotorParams rotors_;
  std::array<RotorGeometry, kRotorCount> geometry_;
  Eigen::Matrix4d effectiveness_;
  Eigen::Matrix4d allocation_;
  double max_total_thrust_N_;
  Eigen::Vector3d torque_arm_B_m_ = Eigen::Vector3d::Zero();
  bool plus_;
};

}  // namespace slungsim
