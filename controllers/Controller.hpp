#pragma once
// The one interface every control law implements. Controllers see plain data only: no Bullet
// types ever cross this boundary. Frames and signs are those of docs/MODEL.md:
// world W is x forward, y left, z up; body B is FLU; thrust along +z_B.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace slungsim {

/// The payload as a controller may see it (world frame): every link's direction and how it
/// turns, the load, and the direction at the attachment, from which alpha and beta are derived.
/// For the rod it is one link; for the cable the straight line from the attachment to the load.
struct PayloadObservation {
  std::vector<Eigen::Vector3d> link_dir_W{Eigen::Vector3d(0.0, 0.0, -1.0)};  ///< unit, top -> end
  std::vector<Eigen::Vector3d> link_dir_rate_W{Eigen::Vector3d::Zero()};     ///< d/dt [1/s]
  Eigen::Vector3d load_p_W = Eigen::Vector3d::Zero();  ///< the load's centre [m]
  Eigen::Vector3d load_v_W = Eigen::Vector3d::Zero();  ///< [m/s]
  /// Unit vector from the attachment along the payload (the first link, the cable's line).
  Eigen::Vector3d attachment_dir_W{0.0, 0.0, -1.0};
  Eigen::Vector3d attachment_dir_rate_W = Eigen::Vector3d::Zero();  ///< d/dt [1/s]
  double line_tension_N = 0.0;  ///< cable: its pull at the attachment (>= 0); 0 otherwise
  bool line_taut = true;        ///< cable: the line is at (or beyond) its length
};

/// What the controller measures at a control tick (true state unless a sensor model is added).
struct Observation {
  double t_s = 0.0;                                          ///< simulated time
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             ///< vehicle CoM position [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             ///< vehicle CoM velocity [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< body-to-world attitude
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  ///< body angular rate, body frame [rad/s]
  double alpha_rad = 0.0;         ///< rod angle from down-vertical in world x–z, + toward +x
  double alpha_rate_rad_s = 0.0;  ///< d(alpha)/dt
  double beta_rad = 0.0;          ///< rod angle from down-vertical in world y–z, + toward +y
  double beta_rate_rad_s = 0.0;   ///< d(beta)/dt
  /// The payload block (true state; the sensor model delays it with the rest but adds its
  /// noise to alpha and beta only). alpha and beta are the angles of attachment_dir_W.
  PayloadObservation payload;
};

/// What the vehicle should do at time t (position, velocity, acceleration feed-forward, yaw).
struct Reference {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  ///< [m/s^2]
  double yaw_rad = 0.0;
};

/// Collective thrust along +z_B and body torques; the vehicle's mixer turns it into rotor forces.
struct Command {
  double thrust_N = 0.0;
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();  ///< (roll, pitch, yaw) torques
  /// True when the law could not act on its input (non-finite observation or reference) and
  /// returned its fail-safe instead; the Simulation counts these events (RunResult).
  bool fail_safe = false;
};

/// What a controller may know about the plant it flies (nominal model values, SI units).
struct PlantModel {
  double vehicle_mass_kg = 0.6;
  double payload_mass_kg = 0.1;  ///< slung mass (plus rod mass, if any)
  double rod_length_m = 0.2;     ///< attachment to the load (the rod; a chain's or cable's length)
  Eigen::Vector3d inertia_B_kgm2{0.0075, 0.0075, 0.013};  ///< vehicle principal inertia
  double gravity_m_s2 = 9.81;
  double arm_length_m = 0.16;       ///< the layout's nominal arm (RotorParams::arm_length_m)
  double max_rotor_thrust_N = 4.0;  ///< per rotor
  /// The layout's authority (engine/Mixer.hpp): the largest collective thrust, and per body axis
  /// the lever of one unit of rotor force and the largest torque about that axis alone. Defaults:
  /// the paper's "+" layout of four 4 N rotors on 0.16 m arms (yaw: 2 x 0.016 m per newton).
  double max_thrust_N = 16.0;
  Eigen::Vector3d torque_arm_B_m{0.16, 0.16, 0.032};
  Eigen::Vector3d max_torque_B_Nm{0.64, 0.64, 0.128};
  double control_period_s = 0.004;
  double totalMass_kg() const { return vehicle_mass_kg + payload_mass_kg; }
};

/// A control law called at a fixed rate; its Command is held (zero-order hold) until the next call.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Called once per control period (the period is fixed and known at construction).
  virtual Command update(const Observation& observation, const Reference& reference) = 0;
  /// Clears all internal state (integrals, filters, observers).
  virtual void reset() = 0;
  virtual std::string_view name() const = 0;
  /// A copy with the same internal state, for exact snapshots (engine/SimState.hpp); null when
  /// the controller cannot be copied (its state is then not part of a snapshot).
  virtual std::unique_ptr<Controller> clone() const { return nullptr; }
};

/// Anything that gives the desired trajectory as a function of time.
class ReferenceTrajectory {
 public:
  virtual ~ReferenceTrajectory() = default;
  virtual Reference at(double t_s) const = 0;
  /// Times in [0, until_s] at which the reference velocity changes abruptly (used by metrics:
  /// swing after stop), ascending; of changes closer than min_spacing_s (e.g. one log period:
  /// what the metrics can tell apart) only the first is kept. The count is therefore bounded by
  /// the horizon, never by a user's cycle count. Throws std::invalid_argument for a non-finite
  /// until_s or a negative/non-finite min_spacing_s.
  virtual std::vector<double> abruptChangeTimes_s(double until_s, double min_spacing_s) const {
    checkHorizon(until_s, min_spacing_s);
    return {};
  }

 protected:
  static void checkHorizon(double until_s, double min_spacing_s) {
    if (!std::isfinite(until_s)) {
      throw std::invalid_argument("abruptChangeTimes_s: until_s must be finite");
    }
    if (!(min_spacing_s >= 0) || !std::isfinite(min_spacing_s)) {
      throw std::invalid_argument("abruptChangeTimes_s: min_spacing_s must be finite and >= 0");
    }
  }
};

}  // namespace slungsim
