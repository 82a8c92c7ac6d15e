#pragma once
// The team interface beside Controller (controllers/Controller.hpp): N vehicles carry one payload
// on N lines. A team law sees every vehicle as a single-vehicle law does (Observation), the
// payload as a rigid body with its lines (TeamPayloadState) and the PAYLOAD's reference, and
// writes one Command per vehicle. Plain data only, as for Controller: no Bullet type crosses this
// boundary. Frames and signs are those of docs/MODEL.md: world W is x forward, y left, z up.
//
// The laws: DecentralizedTeam (N single-vehicle laws on formation offsets) and
// CooperativeGeometricTeam (payload wrench -> line tensions -> thrust vectors); equations in
// controllers/README.md. Registry: controllers/TeamControllerRegistry.hpp.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "controllers/Controller.hpp"

namespace slungsim {

/// The payload as the team law sees it (world frame W: x fwd, y left, z up). The per-line
/// vectors have one entry per vehicle, in vehicle order.
struct TeamPayloadState {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             ///< payload CoM [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             ///< [m/s]
  Eigen::Quaterniond q_WP = Eigen::Quaterniond::Identity();  ///< payload-to-world attitude
  Eigen::Vector3d w_P = Eigen::Vector3d::Zero();  ///< payload body rate, payload frame [rad/s]
  /// Per line i: unit vector from vehicle i's attachment DOWN to the payload attachment point.
  std::vector<Eigen::Vector3d> line_dir_W;
  std::vector<Eigen::Vector3d> line_dir_rate_W;  ///< d/dt of line_dir_W [1/s]
  std::vector<double> line_tension_N;            ///< >= 0
  std::vector<bool> line_taut;
};

/// Nominal values a team law may know (SI units).
struct TeamPlantModel {
  /// Per vehicle (controllers/Controller.hpp PlantModel; its payload_mass_kg is that vehicle's
  /// static share of the payload, its rod_length_m its line's length).
  std::vector<PlantModel> vehicles;
  double payload_mass_kg = 0.0;
  Eigen::Matrix3d payload_inertia_P_kgm2 = Eigen::Matrix3d::Zero();  ///< about the CoM, frame P
  /// Line i's attachment on the payload, payload frame, from its CoM [m].
  std::vector<Eigen::Vector3d> attachment_P_m;
  /// Line i joins vehicle i's attachment (hinge_offset_m[i] below its CoM) to attachment_P_m[i].
  std::vector<double> line_length_m;
  std::vector<double> hinge_offset_m;  ///< per vehicle: attachment below the CoM along -z_B [m]
  double gravity_m_s2 = 9.81;
  double control_period_s = 0.004;

  std::size_t size() const { return vehicles.size(); }
};

class TeamController {
 public:
  virtual ~TeamController() = default;
  /// observations[i]: vehicle i as a single-vehicle law sees it (its alpha/beta are ITS line's
  /// direction angles); reference: the PAYLOAD's reference (p, v, a, yaw);
  /// commands.size() == observations.size() == the plant's vehicle count (else
  /// std::invalid_argument). Called once per control period.
  virtual void update(std::span<const Observation> vehicles, const TeamPayloadState& payload,
                      const Reference& payload_reference, std::span<Command> commands) = 0;
  /// Clears all internal state (integrals, filters).
  virtual void reset() = 0;
  virtual std::string_view name() const = 0;
  /// A copy with the same internal state (exact snapshots); null when it cannot be copied.
  virtual std::unique_ptr<TeamController> clone() const { return nullptr; }
};

/// Throws std::invalid_argument naming the field when the model cannot describe a team: no
/// vehicle, per-line lists whose size is not the vehicle count, a non-positive or non-finite
/// mass, line length, gravity or control period, a negative hinge offset, a non-finite
/// attachment, an inertia that is not symmetric positive definite, or a vehicle whose
/// control_period_s or gravity_m_s2 is not the team's.
void checkTeamPlant(const TeamPlantModel& plant);

/// Every number of the payload state and of its first `vehicle_count` lines is finite (t_s
/// included); false also when a per-line list is shorter.
bool isFinite(const TeamPayloadState& payload, std::size_t vehicle_count);

/// Throws std::invalid_argument (naming `law`) unless every per-line list of the payload state
/// has `vehicle_count` entries.
void checkPayloadSizes(const TeamPayloadState& payload, std::size_t vehicle_count,
                       std::string_view law);

/// Vehicle i's formation offset from the payload CoM with the lines vertical at rest and the
/// payload level at heading yaw_rad: R_z(yaw) attachment_P_m[i] + (line_length_m[i] +
/// hinge_offset_m[i]) e_z. (Vehicle CoM = payload CoM + offset when every line hangs plumb from a
/// level vehicle.)
Eigen::Vector3d formationOffset_W(const TeamPlantModel& plant, std::size_t i, double yaw_rad);

/// Throws std::invalid_argument unless the three spans have the plant's vehicle count.
void checkTeamSizes(const TeamPlantModel& plant, std::size_t observations, std::size_t commands,
                    std::string_view law);

}  // namespace slungsim
