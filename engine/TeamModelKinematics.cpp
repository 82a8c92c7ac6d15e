// The team's kinematics from its coordinates, and the sums over its bodies (engine/TeamModel.hpp).
#include <algorithm>
#include <cmath>

#include "engine/TeamModelBullet.hpp"

namespace slungsim {

using namespace team_bullet;

const TeamKinematics& TeamModel::kinematics() const {
  if (!kinematics_valid_) {
    computeKinematics();
    kinematics_valid_ = true;
  }
  return kinematics_;
}

// From the coordinates: the payload (the base), then down each branch (engine/TeamModel.hpp).
// A spherical joint's position is the child's rotation in its parent's frame (x, y, z, w), its
// rate the relative angular velocity in the child's frame; the prismatic coordinate is the
// distance along the direction link's z axis.
void TeamModel::computeKinematics() const {
  const btMultiBody& body = *bullet_->body;
  TeamKinematics& k = kinematics_;
  k.vehicles.resize(vehicleCount());
  k.lines.resize(lineCount());
  const btQuaternion& q_PW = body.getWorldToBaseRot();
  k.payload.p_W = toEigen(body.getBasePos());
  k.payload.v_W = toEigen(body.getBaseVel());
  k.payload.w_W = toEigen(body.getBaseOmega());
  k.payload.R_WB =
      Eigen::Quaterniond(q_PW.w(), q_PW.x(), q_PW.y(), q_PW.z()).conjugate().toRotationMatrix();
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const TeamLine& line = params_.lines[i];
    TeamKinematics::Line& l = k.lines[i];
    TeamKinematics::Body& v = k.vehicles[line.vehicle];
    const Eigen::Vector3d r_PA = k.payload.R_WB * line.point_P_m;
    l.p_bottom_W = k.payload.p_W + r_PA;
    l.v_bottom_W = k.payload.v_W + k.payload.w_W.cross(r_PA);
    const Eigen::Matrix3d R_WG =
        k.payload.R_WB * rotationOf(body.getJointPosMultiDof(directionLink(i)));
    const btScalar* wg = body.getJointVelMultiDof(directionLink(i));
    const Eigen::Vector3d w_G = k.payload.w_W + R_WG * Eigen::Vector3d(wg[0], wg[1], wg[2]);
    const Eigen::Vector3d up = R_WG.col(2);
    const double d = body.getJointPos(lineEndLink(i)), d_dot = body.getJointVel(lineEndLink(i));
    l.p_top_W = l.p_bottom_W + d * up;
    l.v_top_W = l.v_bottom_W + w_G.cross(d * up) + d_dot * up;
    l.dir_W = -up;
    l.dir_rate_W = -w_G.cross(up);
    l.length_m = d;
    l.length_rate_m_s = d_dot;
    v.R_WB = R_WG * rotationOf(body.getJointPosMultiDof(vehicleLink(i)));
    const btScalar* wb = body.getJointVelMultiDof(vehicleLink(i));
    v.w_W = w_G + v.R_WB * Eigen::Vector3d(wb[0], wb[1], wb[2]);
    const Eigen::Vector3d r_AV = v.R_WB * -line.point_B_m;
    v.p_W = l.p_top_W + r_AV;
    v.v_W = l.v_top_W + v.w_W.cross(r_AV);
  }
}

const std::vector<double>& TeamModel::lineTensions_N() const {
  return bullet_->tension_N;
}

bool TeamModel::lineTaut(std::size_t line) const {
  const double L = params_.lines[line].line.length_m;
  return bullet_->tension_N[line] > 0 ||
         bullet_->body->getJointPos(lineEndLink(line)) >= L * (1.0 - kTautTolerance);
}

bool TeamModel::finite() const {
  const btMultiBody& body = *bullet_->body;
  const btQuaternion& q = body.getWorldToBaseRot();
  double sum = q.x() + q.y() + q.z() + q.w() + body.getBasePos().x() + body.getBasePos().y() +
               body.getBasePos().z();
  const btScalar* rates = body.getVelocityVector();
  for (int i = 0; i < 6 + body.getNumDofs(); ++i) sum += rates[i];
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const btScalar* q_link = body.getJointPosMultiDof(link);
    for (int j = 0; j < body.getLink(link).m_posVarCount; ++j) sum += q_link[j];
  }
  return std::isfinite(sum);
}

std::vector<TeamModel::BodyState> TeamModel::bodyStates() const {
  const TeamKinematics& k = kinematics();
  std::vector<BodyState> bodies;
  bodies.push_back({k.payload, params_.payload.mass_kg, params_.payload.inertia_P_kgm2});
  const Eigen::Vector3d tiny = Eigen::Vector3d::Constant(kLinkInertia_kgm2);
  const btMultiBody& body = *bullet_->body;
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const TeamKinematics::Line& l = k.lines[i];
    const Eigen::Matrix3d R_WG =
        k.payload.R_WB * rotationOf(body.getJointPosMultiDof(directionLink(i)));
    const btScalar* wg = body.getJointVelMultiDof(directionLink(i));
    const Eigen::Vector3d w_G = k.payload.w_W + R_WG * Eigen::Vector3d(wg[0], wg[1], wg[2]);
    bodies.push_back({{l.p_bottom_W, l.v_bottom_W, R_WG, w_G}, 0.0, tiny});
    bodies.push_back({{l.p_top_W, l.v_top_W, R_WG, w_G}, kLinkMass_kg, tiny});
    const VehicleParams& vp = params_.vehicles[params_.lines[i].vehicle];
    bodies.push_back({k.vehicles[params_.lines[i].vehicle], vp.mass_kg, vp.inertia_B_kgm2});
  }
  return bodies;
}

Eigen::Vector3d TeamModel::linearMomentum_W() const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const BodyState& b : bodyStates()) p += b.mass_kg * b.body.v_W;
  return p;
}

Eigen::Vector3d TeamModel::angularMomentum_W() const {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (const BodyState& b : bodyStates()) {
    const Eigen::Matrix3d I_W = b.body.R_WB * b.inertia_kgm2.asDiagonal() * b.body.R_WB.transpose();
    h += b.body.p_W.cross(b.mass_kg * b.body.v_W) + I_W * b.body.w_W;
  }
  return h;
}

double TeamModel::mechanicalEnergy_J() const {
  double e = 0.0;
  for (const BodyState& b : bodyStates()) {
    const Eigen::Vector3d w_B = b.body.R_WB.transpose() * b.body.w_W;
    e += 0.5 * b.mass_kg * b.body.v_W.squaredNorm() +
         0.5 * w_B.dot(b.inertia_kgm2.asDiagonal() * w_B) +
         b.mass_kg * gravity_m_s2_ * b.body.p_W.z();
  }
  for (std::size_t i = 0; i < lineCount(); ++i) {
    const CableParams& line = params_.lines[i].line;
    const double stretch = kinematics().lines[i].length_m - line.length_m;
    if (line.stiffness_EA_N > 0 && stretch > 0) {
      e += 0.5 * line.stiffness_EA_N / line.length_m * stretch * stretch;
    }
  }
  return e;
}

double TeamModel::totalMass_kg() const {
  double m = params_.payload.mass_kg + kLinkMass_kg * static_cast<double>(lineCount());
  for (const VehicleParams& v : params_.vehicles) m += v.mass_kg;
  return m;
}

}  // namespace slungsim
