#pragma once
// The plain-data state of the simulation at one tick: what telemetry logs, metrics read and the
// renderer draws. No Bullet types; computed once per sample by Simulation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "controllers/Controller.hpp"

namespace slungsim {

/// Positions and velocities of the points that force fields act on, world frame.
struct BodyKinematics {
  Eigen::Vector3d p_vehicle_W = Eigen::Vector3d::Zero();  ///< vehicle CoM [m]
  Eigen::Vector3d v_vehicle_W = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();     ///< body-to-world rotation
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();          ///< body rate [rad/s]
  Eigen::Vector3d p_hinge_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_rod_mid_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_rod_mid_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_mass_W = Eigen::Vector3d::Zero();  ///< slung-mass centre
  Eigen::Vector3d v_mass_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d rod_dir_W{0.0, 0.0, -1.0};          ///< unit vector hinge -> mass
  Eigen::Vector3d w_rod_W = Eigen::Vector3d::Zero();  ///< rod angular velocity [rad/s]
  double rod_length_m = 0.2;
};

/// Aerodynamic quantities reported by the force fields (zero when none are configured).
struct AeroSample {
  Eigen::Vector3d wind_vehicle_W = Eigen::Vector3d::Zero();  ///< air velocity at vehicle [m/s]
  Eigen::Vector3d wind_mass_W = Eigen::Vector3d::Zero();     ///< air velocity at mass [m/s]
  Eigen::Vector3d drag_vehicle_W = Eigen::Vector3d::Zero();  ///< total aero force on vehicle [N]
  Eigen::Vector3d drag_mass_W = Eigen::Vector3d::Zero();     ///< aero force on the mass [N]
  Eigen::Vector3d drag_rod_W = Eigen::Vector3d::Zero();      ///< aero force on the rod [N]
};

struct SimSample {
  std::int64_t tick = 0;
  double t_s = 0.0;
  BodyKinematics body;
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;  ///< ZYX Euler angles
  double alpha_rad = 0.0, alpha_rate_rad_s = 0.0;         ///< absolute rod angle, world x–z plane
  double beta_rad = 0.0, beta_rate_rad_s = 0.0;           ///< absolute rod angle, world y–z plane
  double hinge_alpha_rad = 0.0;               ///< relative joint angle (the stop acts on it)
  Command command;                            ///< held command (after input noise)
  std::array<double, 4> rotor_thrust_N{};     ///< actual rotor forces (after lag, limits)
  std::array<double, 4> rotor_speed_rad_s{};  ///< sqrt(f/k), signed by spin direction
  Reference reference;
  AeroSample aero;
};

}  // namespace slungsim
