#include "controllers/TeamController.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("team plant: " + what);
}

void requirePositive(double value, const std::string& field) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(field + " must be finite and > 0");
}

}  // namespace

void checkTeamPlant(const TeamPlantModel& plant) {
  const std::size_t n = plant.size();
  if (n == 0) fail("vehicles is empty");
  if (plant.attachment_P_m.size() != n || plant.line_length_m.size() != n ||
      plant.hinge_offset_m.size() != n) {
    fail("attachment_P_m, line_length_m and hinge_offset_m need one entry per vehicle (" +
         std::to_string(n) + "), got " + std::to_string(plant.attachment_P_m.size()) + ", " +
         std::to_string(plant.line_length_m.size()) + ", " +
         std::to_string(plant.hinge_offset_m.size()));
  }
  requirePositive(plant.payload_mass_kg, "payload_mass_kg");
  requirePositive(plant.gravity_m_s2, "gravity_m_s2");
  requirePositive(plant.control_period_s, "control_period_s");
  const Eigen::Matrix3d& J = plant.payload_inertia_P_kgm2;
  if (!J.allFinite() || !J.isApprox(J.transpose(), 1e-12) ||
      !(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues().minCoeff() > 0.0)) {
    fail("payload_inertia_P_kgm2 must be symmetric positive definite");
  }
  for (std::size_t i = 0; i < n; ++i) {
    // (Appended, not "[" + ... + "]": GCC 12 warns falsely (-Wrestrict) on that sum.)
    std::string line = "[";
    line += std::to_string(i);
    line += ']';
    if (!plant.attachment_P_m[i].allFinite()) fail("attachment_P_m" + line + " must be finite");
    requirePositive(plant.line_length_m[i], "line_length_m" + line);
    if (!(plant.hinge_offset_m[i] >= 0.0) || !std::isfinite(plant.hinge_offset_m[i])) {
      fail("hinge_offset_m" + line + " must be finite and >= 0");
    }
    const PlantModel& v = plant.vehicles[i];
    requirePositive(v.vehicle_mass_kg, "vehicles" + line + ".vehicle_mass_kg");
    if (v.control_period_s != plant.control_period_s || v.gravity_m_s2 != plant.gravity_m_s2) {
      fail("vehicles" + line + ": control_period_s and gravity_m_s2 must be the team's");
    }
  }
}

bool isFinite(const TeamPayloadState& s, std::size_t n) {
  if (s.line_dir_W.size() < n || s.line_dir_rate_W.size() < n || s.line_tension_N.size() < n) {
    return false;
  }
  if (!std::isfinite(s.t_s) || !s.p_W.allFinite() || !s.v_W.allFinite() ||
      !s.q_WP.coeffs().allFinite() || !s.w_P.allFinite()) {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.line_dir_W[i].allFinite() || !s.line_dir_rate_W[i].allFinite() ||
        !std::isfinite(s.line_tension_N[i])) {
      return false;
    }
  }
  return true;
}

Eigen::Vector3d formationOffset_W(const TeamPlantModel& plant, std::size_t i, double yaw_rad) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(yaw_rad, up) * plant.attachment_P_m.at(i) +
         (plant.line_length_m.at(i) + plant.hinge_offset_m.at(i)) * up;
}

void checkPayloadSizes(const TeamPayloadState& s, std::size_t n, std::string_view law) {
  if (s.line_dir_W.size() != n || s.line_dir_rate_W.size() != n || s.line_tension_N.size() != n ||
      s.line_taut.size() != n) {
    throw std::invalid_argument(
        std::string(law) + ": the payload state needs one entry per line (" + std::to_string(n) +
        ") in line_dir_W, line_dir_rate_W, " + "line_tension_N and line_taut, got " +
        std::to_string(s.line_dir_W.size()) + ", " + std::to_string(s.line_dir_rate_W.size()) +
        ", " + std::to_string(s.line_tension_N.size()) + ", " + std::to_string(s.line_taut.size()));
  }
}

void checkTeamSizes(const TeamPlantModel& plant, std::size_t observations, std::size_t commands,
                    std::string_view law) {
  if (observations != plant.size() || commands != plant.size()) {
    throw std::invalid_argument(std::string(law) + ": the team has " +
                                std::to_string(plant.size()) + " vehicles, got " +
                                std::to_string(observations) + " observations and " +
                                std::to_string(commands) + " commands");
  }
}

}  // namespace slungsim
