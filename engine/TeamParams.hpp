#pragma once
// Parameters of a team: several vehicles carrying one rigid-body payload on lines (issue 19,
// engine/TeamModel.hpp). Plain structs, SI units, immutable after loading; state lives apart.
// The payload frame P sits at the payload's centre of mass with its principal axes.

#include <Eigen/Core>
#include <cstddef>
#include <string_view>
#include <vector>

#include "engine/Params.hpp"

namespace slungsim {

/// The payload's shape, for drawing, contact and drag (its inertia is given separately).
enum class PayloadShape { Box, TriangularPlate, Sphere };

struct RigidPayloadParams {
  double mass_kg = 0.25;
  /// Principal moments about the centre of mass, payload frame (Ixx, Iyy, Izz).
  Eigen::Vector3d inertia_P_kgm2{6.01e-4, 5.89e-4, 1.076e-2};
  PayloadShape shape = PayloadShape::TriangularPlate;
  Eigen::Vector3d box_size_m{0.4, 0.4, 0.02};  ///< box: full edge lengths along x, y, z
  double sphere_radius_m = 0.05;               ///< sphere
  /// Triangular plate: its three corners in the payload frame (the plate's thickness is
  /// box_size_m.z()).
  std::vector<Eigen::Vector3d> plate_corners_P_m{
      {-0.154, -0.267, 0.0}, {0.308, 0.0, 0.0}, {-0.154, 0.267, 0.0}};
};

/// One line from a vehicle to the payload: massless and straight, pulling only when taut, as the
/// single vehicle's cable (CableParams: inextensible with stiffness_EA_N = 0, else a
/// tension-only spring-damper T = max(0, EA/L (d - L) + c d_dot), c = 2 zeta sqrt(k m_reduced)
/// with the reduced mass of the vehicle against the payload).
struct TeamLine {
  std::size_t vehicle = 0;                              ///< index into TeamBodyParams::vehicles
  Eigen::Vector3d point_P_m = Eigen::Vector3d::Zero();  ///< on the payload, payload frame
  Eigen::Vector3d point_B_m{0.0, 0.0, 0.0};             ///< on the vehicle, body frame
  CableParams line;                                     ///< length, stiffness, damping
};

/// The bodies of a team: every vehicle, the payload and one line per vehicle (line i hangs from
/// vehicle lines[i].vehicle; every vehicle carries exactly one line).
struct TeamBodyParams {
  std::vector<VehicleParams> vehicles;
  RigidPayloadParams payload;
  std::vector<TeamLine> lines;
};

/// "box", "triangular_plate" or "sphere".
std::string_view payloadShapeName(PayloadShape shape);

}  // namespace slungsim
