#pragma once
// The complete mutable state of a Simulation at a tick boundary (docs/ARCHITECTURE.md, "Parameters
// and state"; as MuJoCo's mjData next to mjModel): the multibody state, the held and pending
// commands, the motor state, every random stream, the sensor pipeline, the wind/turbulence state,
// the controller's own state and the run's progress. The parameters (SimulationSetup) live apart
// and never change. Simulation::setState(simulation.state()) followed by stepping continues
// bit-for-bit as the original would have; a SimState may be copied freely (branching rollouts,
// resets, reinforcement learning) and applied to any Simulation built from the same setup.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "controllers/Controller.hpp"
#include "engine/DrydenTurbulence.hpp"
#include "engine/RunResult.hpp"
#include "engine/SensorModel.hpp"
#include "engine/SimSample.hpp"

namespace slungsim {

/// Generalised coordinates of the multibody (floating base + joints), exactly as the physics
/// engine stores them (no conversion, so a restore is exact).
struct MultibodyState {
  Eigen::Vector3d base_position_W_m = Eigen::Vector3d::Zero();
  /// World-to-base rotation as stored by the engine, (x, y, z, w).
  Eigen::Vector4d base_rotation_BW_xyzw{0.0, 0.0, 0.0, 1.0};
  Eigen::Vector3d base_velocity_W_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_velocity_W_rad_s = Eigen::Vector3d::Zero();
  /// The joints' position variables, link order: one angle per hinge [rad], a quaternion
  /// (x, y, z, w) per spherical joint, the cable's length coordinate [m].
  std::vector<double> joint_positions;
  /// The joints' velocity variables, link order: one rate per hinge [rad/s], three per spherical
  /// joint (the relative angular velocity in the link frame) [rad/s], the cable's [m/s].
  std::vector<double> joint_velocities;
  double line_tension_N = 0.0;  ///< the cable's tension over the last step (reported, not state)
  /// A team's (engine/TeamModel.hpp): each line's tension over the last step (reported); empty
  /// for one vehicle.
  std::vector<double> line_tensions_N;
};

/// The held command and motor state of the vehicle.
struct ActuatorState {
  Command held_command;           ///< in effect (zero-order hold)
  RotorValues rotor_command_N{};  ///< mixer output of the held command
  RotorValues rotor_force_N{};    ///< motor state (after the lag)
  bool first_command = true;      ///< the rotors spin up to the first command
  bool command_pending = false;   ///< computed, waiting for its jittered tick
  std::int64_t pending_apply_tick = 0;
  Command pending_command;
};

/// Which contact pairs were touching after the last step: an impact is the onset of one
/// (engine/Impacts.hpp).
struct ContactFlags {
  bool vehicle_ground = false;
  std::vector<char> link_ground;  ///< per payload link (BodyKinematics::links), its end sphere
  bool vehicle_load = false;
};

/// Everything that moves for one vehicle besides its bodies: its actuators, its own random
/// streams (vehicle 0's are the run's "input_noise", "timing_jitter" and "sensor_noise"; vehicle
/// i > 0 has the same names suffixed "/vehicle<i>"), its sensor pipeline and its controller.
struct VehicleState {
  ActuatorState actuators;
  std::mt19937_64 input_noise_rng;  ///< stream "input_noise"
  std::mt19937_64 jitter_rng;       ///< stream "timing_jitter"
  SensorModel::State sensors;       ///< stream "sensor_noise" and the latency pipeline
  /// A copy of the controller's internal state (integrators, filters). Null when the controller
  /// cannot be copied (Controller::clone returns null: e.g. a Python controller, which keeps its
  /// own state): setState then leaves the controller as it is.
  std::shared_ptr<const Controller> controller;
};

struct SimState {
  std::int64_t tick = 0;  ///< physics ticks completed
  MultibodyState bodies;
  std::vector<VehicleState> vehicles;                 ///< as SimulationSetup::vehicles
  std::optional<DrydenTurbulence::State> turbulence;  ///< stream "turbulence" and its filters
  AeroSample aero;        ///< what the force fields reported for the last tick
  RunResult progress;     ///< status, message and fail-safe counts so far
  bool finished = false;  ///< the run has ended (completed, diverged, ...)
  ContactFlags contacts;  ///< the pairs touching after the last step (engine/Impacts.hpp)
  bool line_taut = true;  ///< kind cable: the line was taut after the last step
};

}  // namespace slungsim
