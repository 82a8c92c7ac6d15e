#pragma once
// Parameters: plain structs, immutable after loading, SI units on every field. State lives apart
// (engine/SimSample.hpp). Defaults are the paper's Table 1 where it gives a value; the others are
// documented, typical values for a 0.6 kg vehicle with 0.16 m arms (see README, "Model choices").

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/EnumNames.hpp"
#include "engine/RotorFaults.hpp"
#include "engine/Rotors.hpp"

namespace slungsim {

/// One rotor of the layout: where it sits, where it pushes, which way it spins (engine/Mixer.hpp
/// turns the four into the effectiveness matrix).
struct RotorArm {
  double angle_rad = 0.0;  ///< arm azimuth in the body x-y plane, from +x_B toward +y_B
  double length_m = 0.0;   ///< hub distance from the CoM [m]; 0 = RotorParams::arm_length_m
  int spin = +1;           ///< +1 counter-clockwise seen from above (+z_B), -1 clockwise
  Eigen::Vector3d thrust_axis_B = Eigen::Vector3d::UnitZ();  ///< unit direction of its force
};

/// The paper's "+" layout (Section 2.1): rotor 1 at +y, 2 at -y, 3 at -x, 4 at +x; rotors 1, 2
/// spin clockwise, 3, 4 counter-clockwise; every arm arm_length_m long, thrust along +z_B.
inline std::array<RotorArm, kRotorCount> plusLayout() {
  constexpr double kHalfPi = 1.5707963267948966;
  return {{{kHalfPi, 0.0, -1}, {-kHalfPi, 0.0, -1}, {2 * kHalfPi, 0.0, +1}, {0.0, 0.0, +1}}};
}

/// The "x" layout: the "+" turned 45 degrees counter-clockwise seen from above, each rotor keeping
/// its number and spin: 1 at 135 deg (rear left), 2 at -45 deg (front right), 3 at -135 deg (rear
/// right), 4 at 45 deg (front left).
inline std::array<RotorArm, kRotorCount> xLayout() {
  constexpr double kQuarterPi = 0.7853981633974483;
  return {{{3 * kQuarterPi, 0.0, -1},
           {-kQuarterPi, 0.0, -1},
           {-3 * kQuarterPi, 0.0, +1},
           {kQuarterPi, 0.0, +1}}};
}

struct RotorParams {
  double arm_length_m = 0.16;  ///< d: CoM to each rotor unless an arm says otherwise (Table 1)
  std::array<RotorArm, kRotorCount> arms = plusLayout();  ///< the layout; default the paper's "+"
  double max_thrust_N = 4.0;                ///< per rotor; thrust range [0, max_thrust_N]
  double motor_time_constant_s = 0.0;       ///< first-order lag on rotor force; 0 = ideal
  double yaw_moment_per_thrust_m = 0.016;   ///< reaction torque per unit rotor force
  double thrust_coefficient_N_s2 = 1.5e-6;  ///< f = k w^2, only used to report rotor speed
};

struct VehicleParams {
  double mass_kg = 0.6;                                   ///< M (paper Table 1)
  Eigen::Vector3d inertia_B_kgm2{0.0075, 0.0075, 0.013};  ///< principal (Ixx, Iyy, Izz)
  RotorParams rotors;
  double collision_radius_m = 0.05;  ///< sphere about the CoM that touches the ground
  /// Rotors that fail during the run (engine/RotorFaults.hpp); none by default. The plant only:
  /// plantModelFor and the mixer ignore them.
  std::vector<RotorFault> faults;
};

/// A flat ground z = height_m with contact for the vehicle and the load (off by default: the
/// paper's model has no ground, and its flights start at z = 0 with the mass below it).
struct GroundParams {
  bool enabled = false;
  double height_m = 0.0;     ///< plane height, world z [m]
  double friction = 0.8;     ///< Coulomb coefficient of both bodies against the ground
  double restitution = 0.0;  ///< normal rebound speed / impact speed, in [0, 1]
};

/// What hangs under the vehicle (payload.kind): the paper's rigid rod on a hinge; a chain of
/// rigid links on spherical joints; or a cable, a straight line that can go slack.
enum class PayloadKind { Rod, Chain, Cable };

/// One link of a chain, top to bottom: a straight segment from its upper joint to its lower end,
/// with a point mass at that end and a uniform line mass along it.
struct ChainLink {
  double length_m = 0.2;
  double end_mass_kg = 0.0;   ///< point mass at the lower end (the load's is added to the last)
  double line_mass_kg = 0.0;  ///< uniform along the segment
};

/// The cable kind: a massless line from the attachment to the load that pulls only when taut.
/// Inextensible (stiffness_EA_N = 0): a unilateral constraint, distance <= length_m, whose
/// impulse is the tension (never negative). Elastic: a tension-only spring-damper,
/// T = max(0, EA/L (d - L) + c d_dot) with c = 2 damping_ratio sqrt(k m_reduced).
struct CableParams {
  double length_m = 1.0;        ///< unstretched length, attachment to the load centre
  double stiffness_EA_N = 0.0;  ///< axial stiffness E A; 0 = inextensible
  double damping_ratio = 0.0;   ///< of the elastic line's axial mode (elastic only)
};

/// The reduced mass of the elastic cable's axial mode, load against vehicle [kg]:
/// m_load m_vehicle / (m_load + m_vehicle). The engine's damping c = 2 zeta sqrt(k m_reduced)
/// and the loader's explicit-stability check sqrt(k / m_reduced) dt both take it from here.
inline double cableReducedMass_kg(double load_mass_kg, double vehicle_mass_kg) {
  return load_mass_kg * vehicle_mass_kg / (load_mass_kg + vehicle_mass_kg);
}

struct PayloadParams {
  PayloadKind kind = PayloadKind::Rod;
  double mass_kg = 0.1;             ///< m: the slung point mass, the load (paper Table 1)
  double rod_length_m = 0.2;        ///< l: hinge to the mass centre (paper Table 1; kind rod)
  double rod_mass_kg = 0.0;         ///< uniform rod, 0 = massless (the paper's model)
  double bob_radius_m = 0.0;        ///< solid-sphere bob inertia 2/5 m r^2; 0 = point mass
  double hinge_offset_m = 0.0;      ///< attachment below the vehicle CoM along -z_B; 0 = paper
  bool alpha_limit_enabled = true;  ///< mechanical stop on the hinge (kind rod only)
  double alpha_limit_rad = 0.7853981633974483;  ///< |hinge angle| bound, pi/4 (paper)
  bool alpha_limit_fatal = false;               ///< hitting the stop ends the run with RodLimitHit
  bool beta_enabled = false;           ///< second hinge about x; locked by a bearing in the paper
  double bearing_friction_Nm_s = 0.0;  ///< viscous hinge friction (rod; chain: every joint)
  std::vector<ChainLink> chain;        ///< kind chain: the links, top to bottom
  CableParams cable;                   ///< kind cable
};

/// The payload's links, top to bottom, as the engine builds them: the rod is one link (its mass
/// the load plus the rod mass), the cable one massless line with the load at its end.
inline int payloadLinkCount(const PayloadParams& p) {
  return p.kind == PayloadKind::Chain ? static_cast<int>(p.chain.size()) : 1;
}
/// Attachment to the load along the links when straight (and taut) [m].
inline double payloadLength_m(const PayloadParams& p) {
  if (p.kind == PayloadKind::Cable) return p.cable.length_m;
  if (p.kind == PayloadKind::Rod) return p.rod_length_m;
  double total = 0.0;
  for (const ChainLink& link : p.chain) total += link.length_m;
  return total;
}
/// Load plus every link's and the rod's mass [kg].
inline double payloadMass_kg(const PayloadParams& p) {
  if (p.kind == PayloadKind::Cable) return p.mass_kg;
  if (p.kind == PayloadKind::Rod) return p.mass_kg + p.rod_mass_kg;
  double total = p.mass_kg;
  for (const ChainLink& link : p.chain) total += link.end_mass_kg + link.line_mass_kg;
  return total;
}
/// The payload kinds' names (YAML `payload.kind`, summary.json `scene.payload_kind`), in the order
/// messages list them: the one place they are spelled (engine/EnumNames.hpp).
inline constexpr EnumNames<PayloadKind, 3> kPayloadKindNames = {{
    {PayloadKind::Rod, "rod"},
    {PayloadKind::Chain, "chain"},
    {PayloadKind::Cable, "cable"},
}};
/// "rod", "chain" or "cable" (a NUL-terminated view into kPayloadKindNames).
inline const char* payloadKindName(PayloadKind kind) {
  return nameOf(kPayloadKindNames, kind).data();
}
/// The kind named `name` ("rod", "chain", "cable"), if there is one.
inline std::optional<PayloadKind> payloadKindNamed(std::string_view name) {
  return valueNamed(kPayloadKindNames, name);
}

/// Rates are integers of physics ticks: nothing is scheduled by adding floats.
struct RateParams {
  double physics_rate_hz = 1000.0;
  int control_period_ticks = 4;  ///< 250 Hz
  int log_period_ticks = 10;     ///< 100 Hz
  double physicsPeriod_s() const { return 1.0 / physics_rate_hz; }
  double controlRate_hz() const { return physics_rate_hz / control_period_ticks; }
  double logRate_hz() const { return physics_rate_hz / log_period_ticks; }
};

/// Gaussian white noise added to the commanded inputs at every control update (paper Sec. 3).
struct InputNoiseParams {
  double thrust_variance_N2 = 0.0;
  double torque_variance_Nm2 = 0.0;  ///< on each body torque component
};

struct InitialState {
  Eigen::Vector3d p_W_m{3.0, 0.0, 0.0};  ///< paper Table 1: x(0)=3, z(0)=0
  Eigen::Vector3d v_W_m_s = Eigen::Vector3d::Zero();
  double roll_rad = 0.0, pitch_rad = 0.1, yaw_rad = 0.0;  ///< theta(0)=0.1 (Table 1)
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();
  double alpha_rad = 0.1;  ///< absolute rod angle in x–z (Table 1)
  double alpha_rate_rad_s = 0.0;
  double beta_rad = 0.0, beta_rate_rad_s = 0.0;
  /// Kind cable: attachment-to-load distance at the start; 0 = the cable's length (taut). Below
  /// it the line starts slack (e.g. the load resting on the ground under the vehicle).
  double load_distance_m = 0.0;
};

/// One vehicle of a run: its parameters and the state it starts in (SimulationSetup::vehicles).
struct VehicleSetup {
  VehicleParams params;
  InitialState initial;
};

/// A run stops with status Diverged when the state leaves these bounds (or is not finite).
struct DivergenceLimits {
  double max_distance_m = 10000.0;  ///< from the origin
  double max_speed_m_s = 200.0;
  double max_body_rate_rad_s = 200.0;
  /// An impact (engine/Impacts.hpp) of the vehicle on the ground faster than this ends the run
  /// with status Crashed: 2 m/s, the speed of a 0.2 m free fall.
  double max_touchdown_speed_m_s = 2.0;
  /// The same for the load and the payload's links on the ground. The same 2 m/s (a 0.2 m drop):
  /// a load set down from the height of a hand is set down, one dropped from higher is not; the
  /// vehicle and the load meeting each other are held to the smaller of the two limits.
  double max_load_touchdown_speed_m_s = 2.0;
};

/// Run-wide settings; sensor realism lives in SimulationSetup::sensors (engine/SensorModel.hpp).
struct SimulationParams {
  double duration_s = 20.0;
  double gravity_m_s2 = 9.81;
  RateParams rates;
  InputNoiseParams input_noise;
  DivergenceLimits limits;
  GroundParams ground;
  std::uint64_t seed = 1;
};

}  // namespace slungsim
