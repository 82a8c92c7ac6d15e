#pragma once
// Private to the engine's Bullet files (engine/VehicleModel*.cpp, engine/TeamModel*.cpp): the
// conversions between Eigen and Bullet, and a btMultiBody's generalised coordinates read into and
// restored from MultibodyState (engine/SimState.hpp) exactly as Bullet stores them.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "engine/SimState.hpp"

namespace slungsim {
namespace multibody {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
inline Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

/// The base's pose and velocities and every joint's position and velocity variables, link order
/// (the line tensions are the caller's).
inline MultibodyState coordinatesOf(const btMultiBody& body) {
  MultibodyState s;
  s.base_position_W_m = toEigen(body.getBasePos());
  const btQuaternion& q = body.getWorldToBaseRot();
  s.base_rotation_BW_xyzw = Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
  s.base_velocity_W_m_s = toEigen(body.getBaseVel());
  s.base_angular_velocity_W_rad_s = toEigen(body.getBaseOmega());
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btScalar* pos = body.getJointPosMultiDof(i);
    const btScalar* vel = body.getJointVelMultiDof(i);
    s.joint_positions.insert(s.joint_positions.end(), pos, pos + body.getLink(i).m_posVarCount);
    s.joint_velocities.insert(s.joint_velocities.end(), vel, vel + body.getLink(i).m_dofCount);
  }
  return s;
}

/// Throws std::invalid_argument ("... this `model` has ...") when `s` has another number of joint
/// variables than `body`.
inline void checkCoordinateCounts(const btMultiBody& body, const MultibodyState& s,
                                  const std::string& model) {
  const auto positions = static_cast<std::size_t>(body.getNumPosVars());
  const auto velocities = static_cast<std::size_t>(body.getNumDofs());
  if (s.joint_positions.size() != positions || s.joint_velocities.size() != velocities) {
    throw std::invalid_argument(
        "state has " + std::to_string(s.joint_positions.size()) + " joint positions and " +
        std::to_string(s.joint_velocities.size()) + " joint velocities; this " + model + " has " +
        std::to_string(positions) + " and " + std::to_string(velocities));
  }
}

/// Writes the coordinates of `s` (counts checked by the caller) back into `body`.
inline void restoreCoordinates(btMultiBody& body, const MultibodyState& s) {
  const Eigen::Vector4d& q = s.base_rotation_BW_xyzw;
  body.setBasePos(toBt(s.base_position_W_m));
  body.setWorldToBaseRot(btQuaternion(q[0], q[1], q[2], q[3]));
  body.setBaseVel(toBt(s.base_velocity_W_m_s));
  body.setBaseOmega(toBt(s.base_angular_velocity_W_rad_s));
  std::size_t next_q = 0, next_qd = 0;
  for (int i = 0; i < body.getNumLinks(); ++i) {
    body.setJointPosMultiDof(i, s.joint_positions.data() + next_q);
    body.setJointVelMultiDof(i, s.joint_velocities.data() + next_qd);
    next_q += static_cast<std::size_t>(body.getLink(i).m_posVarCount);
    next_qd += static_cast<std::size_t>(body.getLink(i).m_dofCount);
  }
}

}  // namespace multibody
}  // namespace slungsim
