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
  const LinkKinematics& a = k.attachment();
  const RodAngles r = rodAnglesOf(a.dir_W, a.w_W.cross(a.dir_W));
  alpha = r.alpha_rad;
  alpha_rate = r.alpha_rate_rad_s;
  beta = r.beta_rad;
  beta_rate = r.beta_rate_rad_s;
}

Eigen::Vector3d VehicleModel::linearMomentum_W() const {
  const BodyKinematics& k = kinematics();
  if (payload_.kind != PayloadKind::Rod) return linkMomentum_W(k);
  const double lc = mass_props_.com_distance_m;
  const Eigen::Vector3d v_hinge_W =
      k.vehicles.front().v_W +
      (k.vehicles.front().R_WB * k.vehicles.front().w_B)
          .cross(k.vehicles.front().p_attachment_W - k.vehicles.front().p_W);
  const Eigen::Vector3d v_com_W = v_hinge_W + k.links[0].w_W.cross(lc * k.links[0].dir_W);
  Eigen::Vector3d p =
      vehicle_.mass_kg * k.vehicles.front().v_W + mass_props_.link_mass_kg * v_com_W;
  if (payload_.beta_enabled) p += kGimbalMass_kg * v_hinge_W;
  return p;
}

double VehicleModel::mechanicalEnergy_J() const {
  const BodyKinematics& k = kinematics();
  if (payload_.kind != PayloadKind::Rod) return linkEnergy_J(k);
  const HingeState h = hinges();
  const double lc = mass_props_.com_distance_m;
  const Eigen::Vector3d w_W = k.vehicles.front().R_WB * k.vehicles.front().w_B;
  const Eigen::Vector3d v_hinge_W =
      k.vehicles.front().v_W +
      w_W.cross(k.vehicles.front().p_attachment_W - k.vehicles.front().p_W);
  const Eigen::Vector3d v_com_W = v_hinge_W + k.links[0].w_W.cross(lc * k.links[0].dir_W);
  const Eigen::Vector3d p_com_W = k.vehicles.front().p_attachment_W + lc * k.links[0].dir_W;
  Eigen::Matrix3d R_WL = k.vehicles.front().R_WB * rotY(h.alpha_q_rad);
  if (payload_.beta_enabled) R_WL = R_WL * rotX(h.beta_q_rad);
  const Eigen::Vector3d w_rod_L = R_WL.transpose() * k.links[0].w_W;
  const Eigen::Vector3d I_L(mass_props_.inertia_perp_kgm2, mass_props_.inertia_perp_kgm2,
                            mass_props_.inertia_axial_kgm2);
  const double kinetic = 0.5 * vehicle_.mass_kg * k.vehicles.front().v_W.squaredNorm() +
                         0.5 * k.vehicles.front().w_B.dot(
                                   vehicle_.inertia_B_kgm2.cwiseProduct(k.vehicles.front().w_B)) +
                         0.5 * mass_props_.link_mass_kg * v_com_W.squaredNorm() +
                         0.5 * w_rod_L.dot(I_L.cwiseProduct(w_rod_L));
  const double potential = gravity_m_s2_ * (vehicle_.mass_kg * k.vehicles.front().p_W.z() +
                                            mass_props_.link_mass_kg * p_com_W.z());
  return kinetic + potential;
}

// Chain and cable: every link's centre of mass at l_c along it from its top (the cable's load at
// its end, its direction link a 1e-6 kg point at the attachment), moving with the link.
Eigen::Vector3d VehicleModel::linkMomentum_W(const BodyKinematics& k) const {
  Eigen::Vector3d p = vehicle_.mass_kg * k.vehicles.front().v_W;
  if (payload_.kind == PayloadKind::Cable) {
    return p + kGimbalMass_kg * k.links[0].v_top_W + link_props_[0].link_mass_kg * k.v_mass_W;
  }
  for (std::size_t i = 0; i < k.links.size(); ++i) {
    const LinkKinematics& l = k.links[i];
    const double lc = link_props_[i].com_distance_m;
    p += link_props_[i].link_mass_kg * (l.v_top_W + l.w_W.cross(lc * l.dir_W));
  }
  return p;
}

double VehicleModel::linkEnergy_J(const BodyKinematics& k) const {
  const double g = gravity_m_s2_;
  double energy = 0.5 * vehicle_.mass_kg * k.vehicles.front().v_W.squaredNorm() +
                  0.5 * k.vehicles.front().w_B.dot(
                            vehicle_.inertia_B_kgm2.cwiseProduct(k.vehicles.front().w_B)) +
                  g * vehicle_.mass_kg * k.vehicles.front().p_W.z();
  auto rotational = [](const PayloadMassProperties& props, const LinkKinematics& l) {
    const double axial = l.w_W.dot(l.dir_W);
    const double perp2 = l.w_W.squaredNorm() - axial * axial;
    return 0.5 * (props.inertia_perp_kgm2 * perp2 + props.inertia_axial_kgm2 * axial * axial);
  };
  if (payload_.kind == PayloadKind::Cable) {
    const LinkKinematics& l = k.links[0];
    const double m = link_props_[0].link_mass_kg;
    return energy + 0.5 * kGimbalMass_kg * l.v_top_W.squaredNorm() +
           g * kGimbalMass_kg * l.p_top_W.z() + 0.5 * m * k.v_mass_W.squaredNorm() +
           g * m * k.p_mass_W.z() + rotational(link_props_[0], l);
  }
  for (std::size_t i = 0; i < k.links.size(); ++i) {
    const LinkKinematics& l = k.links[i];
    const PayloadMassProperties& props = link_props_[i];
    const Eigen::Vector3d v_com = l.v_top_W + l.w_W.cross(props.com_distance_m * l.dir_W);
    const Eigen::Vector3d p_com = l.p_top_W + props.com_distance_m * l.dir_W;
    energy += 0.5 * props.link_mass_kg * v_com.squaredNorm() + g * props.link_mass_kg * p_com.z() +
              rotational(props, l);
  }
  return energy;
}

}  // namespace slungsim
