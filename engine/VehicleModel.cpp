#include "engine/VehicleModel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/VehicleModelBullet.hpp"

namespace slungsim {

using namespace vehicle_bullet;  // the private helpers of VehicleModel*.cpp

MultibodyState VehicleModel::state() const {
  MultibodyState s = multibody::coordinatesOf(*bullet_->body);
  s.line_tension_N = bullet_->line_tension_N;
  return s;
}

void VehicleModel::setState(const MultibodyState& s) {
  multibody::checkCoordinateCounts(*bullet_->body, s, "model");
  // Contacts keep state of their own in Bullet (persistent manifolds: cached points and applied
  // impulses). It is not part of MultibodyState, so with a ground the caches are emptied, as in
  // a fresh model: the collision algorithms and their manifolds are freed and rebuilt by the next
  // step. (Measured: the continuation also equals the uninterrupted run bit for bit, resting,
  // rolling and bouncing: Bullet 3.24 does not warm-start multibody contacts from them;
  // tests/engine/GroundContactTest.cpp.)
  if (bullet_->ground) bullet_->clearContacts();
  Bullet& b = *bullet_;
  multibody::restoreCoordinates(*b.body, s);
  b.line_tension_N = s.line_tension_N;
  b.body->clearForcesAndTorques();
  b.placeColliders();
  kinematics_valid_ = false;
}

void VehicleModel::applyRotorForces(const RotorValues& f) {
  Bullet& b = *bullet_;
  // The attitude alone (the same expression as the kinematics' R_WB, so the same bits): the
  // whole kinematics are computed only for those who ask (controls, samples, fields, impacts).
  const Eigen::Matrix3d R_WB = kinematics_valid_
                                   ? kinematics_.vehicles.front().R_WB
                                   : Eigen::Matrix3d(attitude_WB().toRotationMatrix());
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero(), torque_W = Eigen::Vector3d::Zero();
  for (int i = 0; i < kRotorCount; ++i) {
    const RotorGeometry& r = rotors_[i];
    const Eigen::Vector3d axis_W = r.thrust_axis_B == Eigen::Vector3d::UnitZ()
                                       ? Eigen::Vector3d(R_WB.col(2))
                                       : Eigen::Vector3d(R_WB * r.thrust_axis_B);
    const Eigen::Vector3d f_W = axis_W * f[i];
    force_W += f_W;
    torque_W += (R_WB * r.position_B_m).cross(f_W);
    // Reaction torque: a rotor spinning counter-clockwise seen from above pushes the body
    // clockwise (-axis), and vice versa.
    torque_W -= axis_W * (r.spin * vehicle_.rotors.yaw_moment_per_thrust_m * f[i]);
  }
  b.body->addBaseForce(toBt(force_W));
  b.body->addBaseTorque(toBt(torque_W));
}

GroundContact VehicleModel::groundContact() const {
  GroundContact c;
  groundContact(c);
  return c;
}

void VehicleModel::groundContact(GroundContact& c) const {
  const Bullet& b = *bullet_;
  c.vehicle_impulse_Ns = c.payload_impulse_Ns = 0.0;
  c.link_impulse_Ns.assign(kinematics().links.size(), 0.0);
  if (b.ground) {
    const btCollisionObject* vehicle = b.body->getBaseCollider();
    const int n = b.dispatcher.getNumManifolds();
    for (int m = 0; m < n; ++m) {
      const btPersistentManifold* manifold = b.dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* other = manifold->getBody0() == b.ground.get() ? manifold->getBody1()
                                       : manifold->getBody1() == b.ground.get()
                                           ? manifold->getBody0()
                                           : nullptr;
      if (other == nullptr) continue;
      double impulse = 0.0;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        impulse += manifold->getContactPoint(p).getAppliedImpulse();
      }
      if (other == vehicle) {
        c.vehicle_impulse_Ns += impulse;
        continue;
      }
      // A payload collider: the rod's or the cable's load (link 0 of the kinematics), or a chain
      // link's end (its own index).
      const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(other);
      const int link = b.kind == PayloadKind::Chain && collider != nullptr ? collider->m_link : 0;
      c.payload_impulse_Ns += impulse;
      c.link_impulse_Ns[static_cast<std::size_t>(link)] += impulse;
    }
  }
  c.vehicle_touching = c.vehicle_impulse_Ns > 0;
  c.payload_touching = c.payload_impulse_Ns > 0;
}

void VehicleModel::applyPointForces(const std::vector<PointForce>& forces) {
  if (forces.empty()) return;
  Bullet& b = *bullet_;
  const BodyKinematics& k = kinematics();  // once for all forces of this tick
  const VehicleKinematics& vehicle = k.vehicles.front();
  auto on_vehicle = [&](const Eigen::Vector3d& point_W, const Eigen::Vector3d& force_W) {
    b.body->addBaseForce(toBt(force_W));
    b.body->addBaseTorque(toBt((point_W - vehicle.p_W).cross(force_W)));
  };
  const int vehicle_count = static_cast<int>(k.vehicles.size());
  const int link_count = static_cast<int>(k.links.size());
  for (const PointForce& pf : forces) {
    const int index = pf.body.index;
    const bool on_a_vehicle = pf.body.kind == BodyKind::Vehicle;
    if (index < 0 || index >= (on_a_vehicle ? vehicle_count : link_count)) {
      throw std::out_of_range(std::string("a force on ") + (on_a_vehicle ? "vehicle " : "link ") +
                              std::to_string(index) + ", which this model does not have");
    }
    const int link = index;
    if (on_a_vehicle) {
      on_vehicle(pf.point_W, pf.force_W);
    } else if (b.kind == PayloadKind::Rod) {
      const Eigen::Vector3d link_com_W =
          vehicle.p_attachment_W + k.links[0].dir_W * bullet_->mass_props.com_distance_m;
      b.body->addLinkForce(b.rod_link, toBt(pf.force_W));
      b.body->addLinkTorque(b.rod_link, toBt((pf.point_W - link_com_W).cross(pf.force_W)));
    } else if (b.kind == PayloadKind::Chain) {
      const LinkKinematics& l = k.links[link];
      const Eigen::Vector3d link_com_W = l.p_top_W + l.dir_W * link_props_[link].com_distance_m;
      b.body->addLinkForce(link, toBt(pf.force_W));
      b.body->addLinkTorque(link, toBt((pf.point_W - link_com_W).cross(pf.force_W)));
    } else {
      // The massless line carries a force at distance s from the attachment to its two ends:
      // s/d of it to the load, the rest to the vehicle at the attachment.
      const LinkKinematics& l = k.links[0];
      const double share =
          l.length_m > 0 ? std::clamp((pf.point_W - l.p_top_W).dot(l.dir_W) / l.length_m, 0.0, 1.0)
                         : 1.0;
      b.body->addLinkForce(b.rod_link, toBt(share * pf.force_W));
      if (share < 1.0) on_vehicle(l.p_top_W, (1.0 - share) * pf.force_W);
    }
  }
}

void VehicleModel::step() {
  Bullet& b = *bullet_;
  if (payload_.bearing_friction_Nm_s > 0 && b.kind != PayloadKind::Cable) {
    for (int i = 0; i < b.body->getNumLinks(); ++i) {
      const int dofs = b.body->getLink(i).m_dofCount;
      const btScalar* qd = b.body->getJointVelMultiDof(i);
      for (int dof = 0; dof < dofs; ++dof) {
        if (dofs == 1) {
          b.body->addJointTorque(i, -payload_.bearing_friction_Nm_s * b.body->getJointVel(i));
        } else {
          b.body->addJointTorqueMultiDof(i, dof, -payload_.bearing_friction_Nm_s * qd[dof]);
        }
      }
    }
  }
  const CableParams& cable = payload_.cable;
  const bool elastic = b.kind == PayloadKind::Cable && cable.stiffness_EA_N > 0;
  if (elastic) {
    // Tension-only spring-damper along the line, explicit in the step (stable while
    // sqrt(k/m) dt < 2; the loader checks it).
    const double k = cable.stiffness_EA_N / cable.length_m;
    const double m_load = link_props_.front().link_mass_kg;
    const double m_reduced = cableReducedMass_kg(m_load, vehicle_.mass_kg);
    const double c = 2.0 * cable.damping_ratio * std::sqrt(k * m_reduced);
    const double stretch = b.body->getJointPos(1) - cable.length_m;
    b.line_tension_N = std::max(0.0, k * stretch + c * b.body->getJointVel(1));
    b.body->addJointTorque(1, -b.line_tension_N);
  }
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  if (b.direct) {
    b.stepDirect(dt_s_);
  } else {
    b.world->stepSimulation(dt_s_, 0, dt_s_);
  }
  if (b.kind == PayloadKind::Cable && !elastic) {
    // The limit's upper row pulls the load back toward the attachment; its impulse over dt is
    // the tension (the lower row, at kCableMinDistance, pushes and is not tension).
    double impulse = 0.0;
    for (int row = 0; row < b.cable_limit->getNumRows(); ++row) {
      impulse += std::abs(b.cable_limit->getAppliedImpulse(row));
    }
    const bool near_length = b.body->getJointPos(1) > 0.5 * cable.length_m;
    b.line_tension_N = near_length ? impulse / dt_s_ : 0.0;
  }
  kinematics_valid_ = false;
}

double VehicleModel::lineTension_N() const {
  return bullet_->line_tension_N;
}

bool VehicleModel::lineTaut() const {
  const Bullet& b = *bullet_;
  return b.kind != PayloadKind::Cable || b.line_tension_N > 0 ||
         b.body->getJointPos(1) >= payload_.cable.length_m * (1.0 - 1e-9);
}

Eigen::Quaterniond VehicleModel::attitude_WB() const {
  const btQuaternion q_BW = bullet_->body->getWorldToBaseRot();
  return Eigen::Quaterniond(q_BW.w(), q_BW.x(), q_BW.y(), q_BW.z()).conjugate().normalized();
}

VehicleModel::BaseMotion VehicleModel::baseMotion() const {
  const btMultiBody& body = *bullet_->body;
  BaseMotion m;
  m.p_W = toEigen(body.getBasePos());
  m.v_W = toEigen(body.getBaseVel());
  m.w_W = toEigen(body.getBaseOmega());
  const btQuaternion& q = body.getWorldToBaseRot();
  double sum = q.x() + q.y() + q.z() + q.w();  // any NaN or Inf makes the sum non-finite
  const btScalar* rates = body.getVelocityVector();
  for (int i = 0; i < 6 + body.getNumDofs(); ++i) sum += rates[i];
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const btScalar* q_link = body.getJointPosMultiDof(link);
    for (int j = 0; j < body.getLink(link).m_posVarCount; ++j) sum += q_link[j];
  }
  m.finite = std::isfinite(sum) && m.p_W.allFinite();
  return m;
}

HingeState VehicleModel::hinges() const {
  const Bullet& b = *bullet_;
  HingeState h;
  if (b.kind != PayloadKind::Rod) return h;  // no hinges: ball joints, the cable's slider
  h.alpha_q_rad = b.body->getJointPos(b.alpha_link);
  h.alpha_qd_rad_s = b.body->getJointVel(b.alpha_link);
  if (b.has_beta) {
    h.beta_q_rad = b.body->getJointPos(b.rod_link);
    h.beta_qd_rad_s = b.body->getJointVel(b.rod_link);
  }
  return h;
}

const BodyKinematics& VehicleModel::kinematics() const {
  if (!kinematics_valid_) {
    computeKinematics(kinematics_);  // reuses the links' storage: no allocation per tick
    kinematics_valid_ = true;
  }
  return kinematics_;
}

void VehicleModel::computeKinematics(BodyKinematics& k) const {
  const Bullet& b = *bullet_;
  const Eigen::Matrix3d R_WB = attitude_WB().toRotationMatrix();
  k.vehicles.resize(1);
  VehicleKinematics& v = k.vehicles.front();
  v.R_WB = R_WB;
  v.p_W = toEigen(b.body->getBasePos());
  v.v_W = toEigen(b.body->getBaseVel());
  const Eigen::Vector3d w_W = toEigen(b.body->getBaseOmega());
  v.w_B = R_WB.transpose() * w_W;
  v.p_attachment_W = v.p_W + R_WB * Eigen::Vector3d(0, 0, -payload_.hinge_offset_m);
  const Eigen::Vector3d v_hinge_W = v.v_W + w_W.cross(v.p_attachment_W - v.p_W);
  if (b.kind != PayloadKind::Rod) {
    chainOrCableKinematics(k, w_W, v_hinge_W);
    return;
  }
  const HingeState h = hinges();
  const Eigen::Matrix3d R_WG = R_WB * rotY(h.alpha_q_rad);  // gimbal (or rod) frame
  const Eigen::Matrix3d R_WL = b.has_beta ? Eigen::Matrix3d(R_WG * rotX(h.beta_q_rad)) : R_WG;
  Eigen::Vector3d w_rod_W = w_W + R_WB.col(1) * h.alpha_qd_rad_s;
  if (b.has_beta) w_rod_W += R_WG.col(0) * h.beta_qd_rad_s;
  const double l = payload_.rod_length_m;
  k.links.resize(1);
  LinkKinematics& rod = k.links[0];
  rod.length_m = l;
  rod.length_rate_m_s = 0.0;
  rod.dir_W = -R_WL.col(2);
  rod.p_top_W = v.p_attachment_W;
  rod.v_top_W = v_hinge_W;
  rod.p_mid_W = v.p_attachment_W + 0.5 * l * rod.dir_W;
  rod.v_mid_W = v_hinge_W + w_rod_W.cross(0.5 * l * rod.dir_W);
  rod.p_end_W = v.p_attachment_W + l * rod.dir_W;
  rod.v_end_W = v_hinge_W + w_rod_W.cross(l * rod.dir_W);
  rod.w_W = w_rod_W;
  k.p_mass_W = rod.p_end_W;
  k.v_mass_W = rod.v_end_W;
}

// From the generalised coordinates alone (not Bullet's link caches): each spherical joint's
// quaternion turns the link frame into its parent's (Bullet's convention: the cached
// parent-to-this rotation is its conjugate), and its three rates are the link's angular velocity
// relative to the parent, in the link frame.
void VehicleModel::chainOrCableKinematics(BodyKinematics& k, const Eigen::Vector3d& w_W,
                                          const Eigen::Vector3d& v_hinge_W) const {
  const btMultiBody& body = *bullet_->body;
  auto joint_rotation = [&](int i) {
    const btScalar* q = body.getJointPosMultiDof(i);
    return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  };
  auto joint_rate = [&](int i) {
    const btScalar* qd = body.getJointVelMultiDof(i);
    return Eigen::Vector3d(qd[0], qd[1], qd[2]);
  };
  Eigen::Matrix3d R_parent = k.vehicles.front().R_WB;
  Eigen::Vector3d w_parent = w_W, p_top = k.vehicles.front().p_attachment_W, v_top = v_hinge_W;
  const int n = bullet_->kind == PayloadKind::Chain ? static_cast<int>(link_props_.size()) : 1;
  k.links.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    LinkKinematics& l = k.links[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d R_WL = R_parent * joint_rotation(i);
    const Eigen::Vector3d w_link = w_parent + R_WL * joint_rate(i);
    const bool cable = bullet_->kind == PayloadKind::Cable;
    const double length = cable ? body.getJointPos(1) : link_props_[i].length_m;
    const double length_rate = cable ? body.getJointVel(1) : 0.0;
    l.dir_W = -R_WL.col(2);
    l.w_W = w_link;
    l.length_m = length;
    l.length_rate_m_s = length_rate;
    l.p_top_W = p_top;
    l.v_top_W = v_top;
    l.p_mid_W = p_top + 0.5 * length * l.dir_W;
    l.v_mid_W = v_top + w_link.cross(0.5 * length * l.dir_W) + 0.5 * length_rate * l.dir_W;
    l.p_end_W = p_top + length * l.dir_W;
    l.v_end_W = v_top + w_link.cross(length * l.dir_W) + length_rate * l.dir_W;
    R_parent = R_WL;
    w_parent = w_link;
    p_top = l.p_end_W;
    v_top = l.v_end_W;
  }
  k.p_mass_W = k.links.back().p_end_W;
  k.v_mass_W = k.links.back().v_end_W;
}

}  // namespace slungsim
