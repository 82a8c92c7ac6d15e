// The VehicleModel's quantities derived from its kinematics (no Bullet types here): rod angles,
// momentum and energy, used by the conservation and cross-check tests.
#include <Eigen/Geometry>

#include "engine/VehicleModel.hpp"

namespace slungsim {
namespace {

Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

}  // namespace

void VehicleModel::rodAngles(double& alpha, double& alpha_rate, double& beta,
                             double& beta_rate) const {
  const BodyKinematics& k = kinematics();
  const RodAngles r = rodAnglesOf(k.rod_dir_W, k.w_rod_W.cross(k.rod_dir_W));
  alpha = r.alpha_rad;
  alpha_rate = r.alpha_rate_rad_s;
  beta = r.beta_rad;
  beta_rate = r.beta_rate_rad_s;
}

Eigen::Vector3d VehicleModel::linearMomentum_W() const {
  const BodyKinematics& k = kinematics();
  const double lc = mass_props_.com_distance_m;
  const Eigen::Vector3d v_hinge_W =
      k.v_vehicle_W + (k.R_WB * k.w_B).cross(k.p_hinge_W - k.p_vehicle_W);
  const Eigen::Vector3d v_com_W = v_hinge_W + k.w_rod_W.cross(lc * k.rod_dir_W);
  Eigen::Vector3d p = vehicle_.mass_kg * k.v_vehicle_W + mass_props_.link_mass_kg * v_com_W;
  if (payload_.beta_enabled) p += kGimbalMass_kg * v_hinge_W;
  return p;
}

double VehicleModel::mechanicalEnergy_J() const {
  const BodyKinematics& k = kinematics();
  const HingeState h = hinges();
  const double lc = mass_props_.com_distance_m;
  const Eigen::Vector3d w_W = k.R_WB * k.w_B;
  const Eigen::Vector3d v_hinge_W = k.v_vehicle_W + w_W.cross(k.p_hinge_W - k.p_vehicle_W);
  const Eigen::Vector3d v_com_W = v_hinge_W + k.w_rod_W.cross(lc * k.rod_dir_W);
  const Eigen::Vector3d p_com_W = k.p_hinge_W + lc * k.rod_dir_W;
  Eigen::Matrix3d R_WL = k.R_WB * rotY(h.alpha_q_rad);
  if (payload_.beta_enabled) R_WL = R_WL * rotX(h.beta_q_rad);
  const Eigen::Vector3d w_rod_L = R_WL.transpose() * k.w_rod_W;
  const Eigen::Vector3d I_L(mass_props_.inertia_perp_kgm2, mass_props_.inertia_perp_kgm2,
                            mass_props_.inertia_axial_kgm2);
  const double kinetic = 0.5 * vehicle_.mass_kg * k.v_vehicle_W.squaredNorm() +
                         0.5 * k.w_B.dot(vehicle_.inertia_B_kgm2.cwiseProduct(k.w_B)) +
                         0.5 * mass_props_.link_mass_kg * v_com_W.squaredNorm() +
                         0.5 * w_rod_L.dot(I_L.cwiseProduct(w_rod_L));
  const double potential = gravity_m_s2_ * (vehicle_.mass_kg * k.p_vehicle_W.z() +
                                            mass_props_.link_mass_kg * p_com_W.z());
  return kinetic + potential;
}

}  // namespace slungsim
