#pragma once
// The plain-data state of the simulation at one tick: what telemetry logs, metrics read and the
// renderer draws. No Bullet types; computed once per sample by Simulation.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "controllers/Controller.hpp"
#include "engine/Rotors.hpp"

namespace slungsim {

/// One payload link, world frame: a straight segment from its upper joint (the attachment, for
/// the first) to its lower end, where its end mass (for the last link: the load) sits.
struct LinkKinematics {
  Eigen::Vector3d p_top_W = Eigen::Vector3d::Zero();  ///< upper joint [m]
  Eigen::Vector3d v_top_W = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d p_mid_W = Eigen::Vector3d::Zero();  ///< midpoint [m]
  Eigen::Vector3d v_mid_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_end_W = Eigen::Vector3d::Zero();  ///< lower end [m]
  Eigen::Vector3d v_end_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d dir_W{0.0, 0.0, -1.0};          ///< unit vector top -> end
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();  ///< angular velocity [rad/s]; cable: of dir_W
  double length_m = 0.2;                          ///< top to end now (a cable's distance)
  double length_rate_m_s = 0.0;                   ///< d(length)/dt (0 for a rigid link)
};

/// One vehicle's rigid body, world frame.
struct VehicleKinematics {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             ///< CoM [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             ///< [m/s]
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();        ///< body-to-world rotation
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();             ///< body rate [rad/s]
  Eigen::Vector3d p_attachment_W = Eigen::Vector3d::Zero();  ///< where its payload line hangs
};

/// The body table: every body a force can act on is a kind and an index within that kind (no
/// index arithmetic across kinds). Vehicles are numbered as SimulationSetup::vehicles, payload
/// links top to bottom as BodyKinematics::links (the rod and the cable are one link; a force on
/// the cable's massless line is carried by its two ends).
enum class BodyKind { Vehicle, PayloadLink };
struct BodyId {
  BodyKind kind = BodyKind::Vehicle;
  int index = 0;
  friend bool operator==(const BodyId& a, const BodyId& b) {
    return a.kind == b.kind && a.index == b.index;
  }
  friend bool operator!=(const BodyId& a, const BodyId& b) { return !(a == b); }
};
constexpr BodyId vehicleBody(int vehicle = 0) {
  return {BodyKind::Vehicle, vehicle};
}
constexpr BodyId linkBody(int link) {
  return {BodyKind::PayloadLink, link};
}

/// Positions and velocities of the bodies force fields act on, world frame: the vehicles
/// (vehicleBody(i)) and the payload's links (linkBody(i)), top to bottom.
struct BodyKinematics {
  std::vector<VehicleKinematics> vehicles = std::vector<VehicleKinematics>(1);  ///< >= 1
  std::vector<LinkKinematics> links = std::vector<LinkKinematics>(1);  ///< top to bottom, >= 1
  Eigen::Vector3d p_mass_W = Eigen::Vector3d::Zero();                  ///< the load's centre
  Eigen::Vector3d v_mass_W = Eigen::Vector3d::Zero();
  /// The first link: its direction is the payload's direction at the attachment (alpha, beta).
  const LinkKinematics& attachment() const { return links.front(); }
};

/// Aerodynamic quantities at one vehicle, as the force fields report them.
struct VehicleAero {
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  ///< air velocity at the vehicle [m/s]
  Eigen::Vector3d drag_W = Eigen::Vector3d::Zero();  ///< total aero force on the vehicle [N]
};
/// Aerodynamic quantities reported by the force fields (zero when none are configured).
struct AeroSample {
  std::vector<VehicleAero> vehicles = std::vector<VehicleAero>(1);  ///< as BodyKinematics
  Eigen::Vector3d wind_mass_W = Eigen::Vector3d::Zero();            ///< air velocity at mass [m/s]
  Eigen::Vector3d drag_mass_W = Eigen::Vector3d::Zero();            ///< aero force on the mass [N]
  Eigen::Vector3d drag_rod_W = Eigen::Vector3d::Zero();  ///< on the rod, or every link's line [N]
  /// Zeroes every quantity, keeping the vehicle count (and its storage: no allocation per tick).
  void clear() {
    for (VehicleAero& v : vehicles) v = VehicleAero{};
    wind_mass_W = drag_mass_W = drag_rod_W = Eigen::Vector3d::Zero();
  }
};

/// One vehicle at the sample's tick: attitude, the payload as its line sees it, and its inputs.
struct VehicleSample {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;  ///< ZYX Euler angles
  /// Absolute angles of the payload's direction at this vehicle's attachment (the rod; the first
  /// link; the cable's line), world x–z and y–z planes (MODEL.md).
  double alpha_rad = 0.0, alpha_rate_rad_s = 0.0;
  double beta_rad = 0.0, beta_rate_rad_s = 0.0;
  double hinge_alpha_rad = 0.0;     ///< relative joint angle (rod: the stop acts on it; else 0)
  double line_tension_N = 0.0;      ///< cable: the line's pull at the attachment (>= 0); else 0
  Command command;                  ///< held command (after input noise)
  RotorValues rotor_command_N{};    ///< rotor forces the mixer asked for (in [0, f_max])
  RotorValues rotor_thrust_N{};     ///< actual rotor forces (after lag, limits)
  RotorValues rotor_speed_rad_s{};  ///< sqrt(f/k), signed by spin direction
  Reference reference;              ///< this vehicle's reference at the sample's time
};

struct SimSample {
  std::int64_t tick = 0;
  double t_s = 0.0;
  BodyKinematics body;
  std::vector<VehicleSample> vehicles = std::vector<VehicleSample>(1);  ///< as body.vehicles
  AeroSample aero;
};

}  // namespace slungsim
