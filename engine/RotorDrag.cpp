#include "engine/RotorDrag.hpp"

#include <stdexcept>

namespace slungsim {

RotorDrag::RotorDrag(const Eigen::Vector3d& coefficients_B_N_s_m,
                     std::shared_ptr<const WindField> wind)
    : coefficients_B_N_s_m_(coefficients_B_N_s_m), wind_(std::move(wind)) {
  if (!coefficients_B_N_s_m.allFinite() || (coefficients_B_N_s_m.array() < 0.0).any()) {
    throw std::invalid_argument(
        "drag.rotor_drag_coefficients_B_N_s_m must have every component >= 0");
  }
}

Eigen::Vector3d RotorDrag::force_W_N(const Eigen::Vector3d& coefficients_B_N_s_m,
                                     const Eigen::Matrix3d& R_WB,
                                     const Eigen::Vector3d& v_rel_W_m_s) {
  return -(R_WB * coefficients_B_N_s_m.asDiagonal() * R_WB.transpose() * v_rel_W_m_s);
}

void RotorDrag::accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) {
  for (std::size_t i = 0; i < body.vehicles.size(); ++i) {
    const VehicleKinematics& v = body.vehicles[i];
    const Eigen::Vector3d wind_W = wind_ ? wind_->velocity_W(t_s, v.p_W) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d f_W = force_W_N(coefficients_B_N_s_m_, v.R_WB, v.v_W - wind_W);
    out.forces.push_back({vehicleBody(static_cast<int>(i)), v.p_W, f_W});
    out.aero.vehicles[i].drag_W += f_W;
  }
}

}  // namespace slungsim
