#pragma once
// Quadratic (form) drag on the vehicle body, the load and every payload link's line, with
// v_rel = v_body - v_wind (engine/AERO.md):
//   vehicle (at the CoM, vehicleBody(i)):     F_B = -1/2 rho |v_rel| diag(CdA_B) v_rel_B,
//                                           v_rel_B = R_WB^T v_rel, F_W = R_WB F_B;
//   load (sphere at p_mass_W, last link):   F = -1/2 rho C_d (pi D^2/4) |v_rel| v_rel;
//   line (cylinder in cross-flow, per link): dF/ds = -1/2 rho C_d D |v_n| v_n, v_n = v_rel minus
//       its component along the link, integrated by 5-point Gauss–Legendre over the exposed link
//       s in [0, l] from its top (the last link stops at the load's surface, l - D_mass/2); one
//       PointForce per node on that link, so the moment about its joint is that of the
//       distributed load. A straight link's velocity is affine along it, taken through its
//       v_mid_W and v_end_W; the wind is sampled at every node. The rod is one such link.
// The wind is sampled at the vehicle CoM, along every link and at the load; a null wind is still
// air. Reports vehicles[i].drag_W, drag_mass_W, drag_rod_W (added) in ForceAccumulator::aero.

#include <memory>

#include "engine/AeroParams.hpp"
#include "engine/ForceField.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class QuadraticDrag final : public ForceField {
 public:
  /// Throws std::invalid_argument (naming drag.*) for invalid parameters.
  QuadraticDrag(const DragParams& params, std::shared_ptr<const WindField> wind);

  void accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) override;
  std::string_view name() const override { return "quadratic_drag"; }

  /// -1/2 rho CdA |v_rel| v_rel [N].
  static Eigen::Vector3d quadraticDrag_N(double air_density_kg_m3, double cd_area_m2,
                                         const Eigen::Vector3d& v_rel_m_s);
  /// Vehicle body drag in world [N] for per-body-axis CdA.
  static Eigen::Vector3d vehicleDrag_W_N(double air_density_kg_m3,
                                         const Eigen::Vector3d& cd_area_B_m2,
                                         const Eigen::Matrix3d& R_WB,
                                         const Eigen::Vector3d& v_rel_W_m_s);
  /// Cross-flow drag per unit length of a cylinder with unit axis rod_dir [N/m].
  static Eigen::Vector3d crossFlowDragPerLength_N_m(double air_density_kg_m3, double cd,
                                                    double diameter_m,
                                                    const Eigen::Vector3d& rod_dir_W,
                                                    const Eigen::Vector3d& v_rel_W_m_s);

 private:
  Eigen::Vector3d wind(double t_s, const Eigen::Vector3d& p_W) const;

  DragParams params_;
  std::shared_ptr<const WindField> wind_;
};

}  // namespace slungsim
