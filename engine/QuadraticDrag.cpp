#include "engine/QuadraticDrag.hpp"

#include <algorithm>
#include <array>
#include <numbers>

namespace slungsim {

namespace {
// 5-point Gauss–Legendre on [-1, 1] (exact for polynomials of degree <= 9).
constexpr std::array<double, 5> kGaussNodes{-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights{0.2369268850561891, 0.4786286704993665,
                                              0.5688888888888889, 0.4786286704993665,
                                              0.2369268850561891};
}  // namespace

QuadraticDrag::QuadraticDrag(const DragParams& params, std::shared_ptr<const WindField> wind)
    : params_(params), wind_(std::move(wind)) {
  params_.validate();
}

Eigen::Vector3d QuadraticDrag::wind(double t_s, const Eigen::Vector3d& p_W) const {
  return wind_ ? wind_->velocity_W(t_s, p_W) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d QuadraticDrag::quadraticDrag_N(double air_density_kg_m3, double cd_area_m2,
                                               const Eigen::Vector3d& v_rel_m_s) {
  return -0.5 * air_density_kg_m3 * cd_area_m2 * v_rel_m_s.norm() * v_rel_m_s;
}

Eigen::Vector3d QuadraticDrag::vehicleDrag_W_N(double air_density_kg_m3,
                                               const Eigen::Vector3d& cd_area_B_m2,
                                               const Eigen::Matrix3d& R_WB,
                                               const Eigen::Vector3d& v_rel_W_m_s) {
  const Eigen::Vector3d v_rel_B = R_WB.transpose() * v_rel_W_m_s;
  const Eigen::Vector3d f_B =
      -0.5 * air_density_kg_m3 * v_rel_B.norm() * cd_area_B_m2.cwiseProduct(v_rel_B);
  return R_WB * f_B;
}

Eigen::Vector3d QuadraticDrag::crossFlowDragPerLength_N_m(double air_density_kg_m3, double cd,
                                                          double diameter_m,
                                                          const Eigen::Vector3d& rod_dir_W,
                                                          const Eigen::Vector3d& v_rel_W_m_s) {
  const Eigen::Vector3d v_n = v_rel_W_m_s - rod_dir_W.dot(v_rel_W_m_s) * rod_dir_W;
  return quadraticDrag_N(air_density_kg_m3, cd * diameter_m, v_n);
}

void QuadraticDrag::accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) {
  const double rho = params_.air_density_kg_m3;

  if (params_.vehicleEnabled()) {
    for (std::size_t i = 0; i < body.vehicles.size(); ++i) {
      const VehicleKinematics& v = body.vehicles[i];
      const Eigen::Vector3d v_rel = v.v_W - wind(t_s, v.p_W);
      const Eigen::Vector3d f_W = vehicleDrag_W_N(rho, params_.vehicle_cd_area_B_m2, v.R_WB, v_rel);
      out.forces.push_back({vehicleBody(static_cast<int>(i)), v.p_W, f_W});
      out.aero.vehicles[i].drag_W += f_W;
    }
  }

  const int last_link = static_cast<int>(body.links.size()) - 1;
  if (params_.massEnabled()) {
    const Eigen::Vector3d v_rel = body.v_mass_W - wind(t_s, body.p_mass_W);
    const double area_m2 =
        0.25 * std::numbers::pi * params_.mass_diameter_m * params_.mass_diameter_m;
    const Eigen::Vector3d f_W = quadraticDrag_N(rho, params_.mass_cd * area_m2, v_rel);
    out.forces.push_back({linkBody(last_link), body.p_mass_W, f_W});
    out.aero.drag_mass_W += f_W;
  }

  if (params_.rodEnabled()) {
    for (int link = 0; link <= last_link; ++link) {
      // Every link's line, from its top; the last stops at the load's surface.
      const LinkKinematics& k = body.links[link];
      const double exposed_m = link == last_link
                                   ? std::max(0.0, k.length_m - 0.5 * params_.mass_diameter_m)
                                   : k.length_m;
      if (!(exposed_m > 0.0)) continue;
      const Eigen::Vector3d e = k.dir_W.normalized();
      const double half_l = 0.5 * k.length_m;
      // A straight link: v(s) = v_mid + (s - l/2) (v_end - v_mid) / (l/2).
      const Eigen::Vector3d dv_ds = (k.v_end_W - k.v_mid_W) / half_l;
      for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
        const double s = 0.5 * exposed_m * (kGaussNodes[i] + 1.0);
        const Eigen::Vector3d p = k.p_top_W + s * e;
        const Eigen::Vector3d v = k.v_mid_W + (s - half_l) * dv_ds;
        const Eigen::Vector3d f_W =
            0.5 * exposed_m * kGaussWeights[i] *
            crossFlowDragPerLength_N_m(rho, params_.rod_cd, params_.rod_diameter_m, e,
                                       v - wind(t_s, p));
        out.forces.push_back({linkBody(link), p, f_W});
        out.aero.drag_rod_W += f_W;
      }
    }
  }
}

}  // namespace slungsim
