#pragma once
// Linear rotor drag (blade flapping and induced drag, Faessler et al. 2018):
//   F_W = -R_WB diag(D) R_WB^T v_rel,  v_rel = v_vehicle - v_wind(p_vehicle),
// at the vehicle CoM on vehicleBody(i); D in N s/m per body axis (x, y, z). Adds to
// ForceAccumulator::aero.vehicles[i].drag_W. A null wind is still air.

#include <memory>

#include "engine/ForceField.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class RotorDrag final : public ForceField {
 public:
  /// Throws std::invalid_argument if a coefficient is negative or not finite.
  RotorDrag(const Eigen::Vector3d& coefficients_B_N_s_m, std::shared_ptr<const WindField> wind);

  void accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) override;
  std::string_view name() const override { return "rotor_drag"; }

  static Eigen::Vector3d force_W_N(const Eigen::Vector3d& coefficients_B_N_s_m,
                                   const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_rel_W_m_s);

 private:
  Eigen::Vector3d coefficients_B_N_s_m_;
  std::shared_ptr<const WindField> wind_;
};

}  // namespace slungsim
