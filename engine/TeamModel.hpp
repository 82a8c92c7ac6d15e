#pragma once
// A team's bodies in Bullet (issue 19): several vehicles carrying one rigid-body payload on
// massless lines, one btMultiBody whose floating base is the payload. Each line i is a branch:
//   link 3i    direction link: spherical joint at the payload attachment point_P, its frame's z
//              axis the line's direction UP from the payload to the vehicle (massless; an inertia
//              of kLinkInertia_kgm2 keeps its turn about its own axis, which nothing drives,
//              invertible);
//   link 3i+1  line end: prismatic joint along that z axis, the coordinate is the distance from
//              the payload attachment to the vehicle attachment (kLinkMass_kg at the vehicle's
//              attachment, as the single vehicle's cable has its direction link there);
//   link 3i+2  the vehicle: spherical joint at the line end, its CoM at -point_B in its frame.
// A tree, no closed loop: Featherstone's articulated-body algorithm is exact for it. The
// inextensible line's unilateral limit (kMinDistanceFraction L <= d <= L) is solved here, for all
// lines together, as one small complementarity problem solved exactly (active set) on the
// velocities after the forces: each step ends within every limit, a line that jerks taut stops
// perfectly inelastically, and the impulse of a row is its line's tension times dt. The
// alternative, one multibody per vehicle joined by two-body constraints, would leave the coupling
// of the lines to Bullet's iterative solver (10 Gauss-Seidel sweeps by default): the tensions of a
// payload held by three lines would not converge to the statics, and the lines would stretch.
// Elastic lines are a tension-only spring-damper on the prismatic coordinate. No Bullet world is
// built: the multibody is stepped directly (no colliders: contacts between the team's bodies are
// checked geometrically, engine/TeamGeometry.hpp). Bullet's damping is zeroed.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "engine/Mixer.hpp"
#include "engine/Rotors.hpp"
#include "engine/SimState.hpp"
#include "engine/TeamParams.hpp"

namespace slungsim {

/// Where the team starts: the payload's pose and rigid velocity, and per line its direction and
/// the attachments' distance; each vehicle's attitude. The whole team moves as one rigid body
/// with the payload's velocity and angular velocity (every joint rate zero).
struct TeamInitialState {
  Eigen::Vector3d payload_p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond payload_q_WP = Eigen::Quaterniond::Identity();
  Eigen::Vector3d payload_v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d payload_w_W = Eigen::Vector3d::Zero();
  /// Per line: unit vector from the vehicle's attachment DOWN to the payload's; empty = straight
  /// down for every line.
  std::vector<Eigen::Vector3d> line_dir_W;
  /// Per line: the attachments' distance; empty or 0 = the line's length (taut).
  std::vector<double> line_distance_m;
  /// Per vehicle: body-to-world attitude; empty = level, yaw 0.
  std::vector<Eigen::Quaterniond> vehicle_q_WB;
};

/// The team's bodies, world frame.
struct TeamKinematics {
  struct Body {
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();       ///< CoM [m]
    Eigen::Vector3d v_W = Eigen::Vector3d::Zero();       ///< [m/s]
    Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< body-to-world
    Eigen::Vector3d w_W = Eigen::Vector3d::Zero();       ///< angular velocity, world [rad/s]
  };
  struct Line {
    Eigen::Vector3d p_top_W = Eigen::Vector3d::Zero();  ///< the vehicle's attachment
    Eigen::Vector3d v_top_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_bottom_W = Eigen::Vector3d::Zero();  ///< the payload's attachment
    Eigen::Vector3d v_bottom_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d dir_W{0.0, 0.0, -1.0};  ///< unit, top -> bottom
    Eigen::Vector3d dir_rate_W = Eigen::Vector3d::Zero();
    double length_m = 0.0;  ///< top to bottom now
    double length_rate_m_s = 0.0;
  };
  Body payload;
  std::vector<Body> vehicles;
  std::vector<Line> lines;
};

class TeamModel {
 public:
  /// Throws std::invalid_argument for non-physical parameters or a line naming no vehicle (every
  /// vehicle must carry exactly one line).
  TeamModel(const TeamBodyParams& params, double gravity_m_s2, double dt_s);
  ~TeamModel();
  TeamModel(const TeamModel&) = delete;
  TeamModel& operator=(const TeamModel&) = delete;

  /// Throws std::invalid_argument for non-finite values, a line direction that is not unit, or a
  /// distance outside [kMinDistanceFraction L, L].
  void setInitialState(const TeamInitialState& initial);
  /// The generalised coordinates exactly as Bullet stores them (base: the payload; joints in link
  /// order), and their exact restore. Throws std::invalid_argument for a state of another team.
  MultibodyState state() const;
  void setState(const MultibodyState& state);

  /// Vehicle `vehicle`'s rotor forces along their thrust axes at the rotor positions, with each
  /// rotor's reaction torque (as VehicleModel). Accumulates until the next step().
  void applyRotorForces(std::size_t vehicle, const RotorValues& rotor_forces_N);
  /// A force at a world point on vehicle `vehicle` or (vehicle < 0) on the payload, with its
  /// moment about that body's CoM. Accumulates until the next step().
  void applyForce(int vehicle, const Eigen::Vector3d& force_W_N, const Eigen::Vector3d& point_W_m);
  /// Exactly one step of dt; clears the applied forces.
  void step();

  const TeamKinematics& kinematics() const;
  /// Per line: its pull over the last step (>= 0) [N].
  const std::vector<double>& lineTensions_N() const;
  /// Line `line` pulled over the last step or is at its length (to 1e-9 relative).
  bool lineTaut(std::size_t line) const;
  /// Every coordinate and rate is finite.
  bool finite() const;

  /// Of every body (the line ends too, whose masses are kLinkMass_kg) [kg m/s].
  Eigen::Vector3d linearMomentum_W() const;
  /// About the world origin [kg m^2/s].
  Eigen::Vector3d angularMomentum_W() const;
  /// Kinetic + potential (z = 0) + the elastic lines' stored energy [J].
  double mechanicalEnergy_J() const;
  double totalMass_kg() const;

  const TeamBodyParams& params() const { return params_; }
  std::size_t vehicleCount() const { return params_.vehicles.size(); }
  std::size_t lineCount() const { return params_.lines.size(); }

  static constexpr double kLinkMass_kg = 1e-6;  ///< direction link and line end
  static constexpr double kLinkInertia_kgm2 = 1e-10;
  static constexpr double kMinDistanceFraction = 0.01;  ///< the line's lower limit, x length
  static constexpr int kMaxLines = 16;                  ///< vehicles (one line each) at most

 private:
  struct Bullet;
  /// One body of the multibody (the payload, or a link) in the current state, with its mass.
  struct BodyState {
    TeamKinematics::Body body;
    double mass_kg = 0.0;
    Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();  ///< principal, body frame
  };
  void computeKinematics() const;
  /// Every body (payload, then the links in order), for the sums.
  std::vector<BodyState> bodyStates() const;
  void solveLineLimits();
  TeamBodyParams params_;
  double gravity_m_s2_, dt_s_;
  std::vector<std::array<RotorGeometry, kRotorCount>> rotors_;
  std::vector<int> line_of_vehicle_;
  std::unique_ptr<Bullet> bullet_;
  mutable TeamKinematics kinematics_;
  mutable bool kinematics_valid_ = false;
};

}  // namespace slungsim
