#pragma once
// Team plants and at-rest states shared by the team-law tests (TeamController.hpp).

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "controllers/TeamController.hpp"

namespace slungsim::test {

/// A team of `n` default vehicles (PlantModel defaults, payload share m/n) on lines of
/// `line_length_m` with `hinge_m` hinge offsets.
inline TeamPlantModel teamPlant(const std::vector<Eigen::Vector3d>& attachments_P_m,
                                double payload_mass_kg, const Eigen::Matrix3d& J_P,
                                double line_length_m, double hinge_m) {
  TeamPlantModel plant;
  const std::size_t n = attachments_P_m.size();
  for (std::size_t i = 0; i < n; ++i) {
    PlantModel v;
    v.payload_mass_kg = payload_mass_kg / static_cast<double>(n);
    v.rod_length_m = line_length_m;
    plant.vehicles.push_back(v);
  }
  plant.payload_mass_kg = payload_mass_kg;
  plant.payload_inertia_P_kgm2 = J_P;
  plant.attachment_P_m = attachments_P_m;
  plant.line_length_m.assign(n, line_length_m);
  plant.hinge_offset_m.assign(n, hinge_m);
  return plant;
}

/// RotorTM's triangular plate (issue 19): 0.25 kg, its inertia and attachments, 0.5 m lines.
inline TeamPlantModel trianglePlate(double hinge_m = 0.05) {
  return teamPlant({{-0.154, -0.267, 0.011}, {0.308, 0.0, 0.011}, {-0.154, 0.267, 0.011}}, 0.25,
                   Eigen::Vector3d(6.01e-4, 5.89e-4, 1.076e-2).asDiagonal(), 0.5, hinge_m);
}

/// The payload at rest at p_W with attitude q_WP, every line along its given direction.
inline TeamPayloadState restingPayload(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WP,
                                       const std::vector<Eigen::Vector3d>& line_dir_W) {
  TeamPayloadState s;
  s.p_W = p_W;
  s.q_WP = q_WP;
  s.line_dir_W = line_dir_W;
  s.line_dir_rate_W.assign(line_dir_W.size(), Eigen::Vector3d::Zero());
  s.line_tension_N.assign(line_dir_W.size(), 0.0);
  s.line_taut.assign(line_dir_W.size(), true);
  return s;
}

/// A vehicle at rest at p_W whose body z is along thrust_W (heading yaw_rad).
inline Observation restingVehicle(const Eigen::Vector3d& p_W, const Eigen::Vector3d& thrust_W,
                                  double yaw_rad) {
  Observation o;
  o.p_W = p_W;
  const Eigen::Vector3d z = thrust_W.normalized();
  const Eigen::Vector3d y =
      z.cross(Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0.0)).normalized();
  Eigen::Matrix3d R;
  R << y.cross(z), y, z;
  o.q_WB = Eigen::Quaterniond(R);
  return o;
}

}  // namespace slungsim::test
