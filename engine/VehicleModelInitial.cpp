// VehicleModel::setInitialState: the base placed from the initial pose and rates, the payload's
// joints set so the payload has the requested absolute direction and rate (engine/RodAngles.hpp).
#include "engine/VehicleModel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/VehicleModelBullet.hpp"

namespace slungsim {

using namespace vehicle_bullet;  // the private helpers of VehicleModel*.cpp

namespace {

/// The initial state's fields that must be finite, by their InitialState names (the loader has
/// already refused a non-finite key with its position; this guards states built in code).
void requireFinite(const InitialState& s) {
  auto finite = [](bool ok, const char* name) {
    if (!ok) throw std::invalid_argument(std::string("initial state: ") + name + " must be finite");
  };
  finite(s.p_W_m.allFinite(), "p_W_m");
  finite(s.v_W_m_s.allFinite(), "v_W_m_s");
  finite(s.w_B_rad_s.allFinite(), "w_B_rad_s");
  finite(std::isfinite(s.roll_rad), "roll_rad");
  finite(std::isfinite(s.pitch_rad), "pitch_rad");
  finite(std::isfinite(s.yaw_rad), "yaw_rad");
}

}  // namespace

void VehicleModel::setInitialState(const InitialState& s) {
  requireFinite(s);
  const Eigen::Quaterniond q_WB = Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(s.pitch_rad, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(s.roll_rad, Eigen::Vector3d::UnitX());
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  Bullet& b = *bullet_;
  b.body->setBasePos(toBt(s.p_W_m));
  const Eigen::Quaterniond q_BW = q_WB.conjugate();
  b.body->setWorldToBaseRot(btQuaternion(q_BW.x(), q_BW.y(), q_BW.z(), q_BW.w()));
  b.body->setBaseVel(toBt(s.v_W_m_s));
  const Eigen::Vector3d w_W = R_WB * s.w_B_rad_s;
  b.body->setBaseOmega(toBt(w_W));
  if (payload_.kind == PayloadKind::Rod) {
    setInitialHinges(s, R_WB, w_W);
  } else {
    setInitialLine(s, R_WB, w_W);
  }
  b.body->clearForcesAndTorques();
  b.placeColliders();
  kinematics_valid_ = false;
}

void VehicleModel::setInitialHinges(const InitialState& s, const Eigen::Matrix3d& R_WB,
                                    const Eigen::Vector3d& w_W) {
  Bullet& b = *bullet_;
  const HingeState h = hingeStateFor(s, payload_, R_WB, w_W);
  b.body->setJointPos(b.alpha_link, h.alpha_q_rad);
  b.body->setJointVel(b.alpha_link, h.alpha_qd_rad_s);
  if (b.has_beta) {
    b.body->setJointPos(b.rod_link, h.beta_q_rad);
    b.body->setJointVel(b.rod_link, h.beta_qd_rad_s);
  }
}

// Chain and cable start straight along the requested direction, turning as one.
void VehicleModel::setInitialLine(const InitialState& s, const Eigen::Matrix3d& R_WB,
                                  const Eigen::Vector3d& w_W) {
  Bullet& b = *bullet_;
  const LineDirection line = initialLineDirection(s);
  const Eigen::Vector3d d_B = R_WB.transpose() * line.d_W;
  const Eigen::Quaterniond q_BL =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(0, 0, -1), d_B).normalized();
  const Eigen::Matrix3d R_WL = R_WB * q_BL.toRotationMatrix();
  const Eigen::Vector3d w_line_W = line.d_W.cross(line.d_dot_W);
  const Eigen::Vector3d qd_L = R_WL.transpose() * (w_line_W - w_W);  // relative, link frame
  btScalar q0[4] = {q_BL.x(), q_BL.y(), q_BL.z(), q_BL.w()};
  btScalar qd0[3] = {qd_L.x(), qd_L.y(), qd_L.z()};
  b.body->setJointPosMultiDof(0, q0);
  b.body->setJointVelMultiDof(0, qd0);
  if (payload_.kind == PayloadKind::Chain) {
    btScalar identity[4] = {0, 0, 0, 1}, still[3] = {0, 0, 0};
    for (int i = 1; i < b.body->getNumLinks(); ++i) {
      b.body->setJointPosMultiDof(i, identity);
      b.body->setJointVelMultiDof(i, still);
    }
    return;
  }
  const double L = payload_.cable.length_m;
  const double distance = s.load_distance_m > 0 ? s.load_distance_m : L;
  if (!(distance <= L) || !(distance >= kCableMinDistance * L)) {
    throw std::invalid_argument("initial state: load_distance_m must be in [" +
                                std::to_string(kCableMinDistance * L) + ", " + std::to_string(L) +
                                "] (the cable's length_m), got " + std::to_string(distance));
  }
  b.body->setJointPos(1, distance);
  b.body->setJointVel(1, 0.0);
}

}  // namespace slungsim
