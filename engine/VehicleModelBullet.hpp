#pragma once
// Private to engine/VehicleModel*.cpp, the only files that see Bullet: the Bullet objects behind
// VehicleModel's pimpl, the conversions, the constants of the model, and the cable's limit.
// VehicleModelBuild.cpp builds them from the parameters; VehicleModel.cpp runs them.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "engine/SlungPayload.hpp"
#include "engine/VehicleModel.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "slungsim needs Bullet in double precision");

namespace slungsim {
namespace vehicle_bullet {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
inline Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

inline Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
inline Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

constexpr double kGimbalMass_kg = VehicleModel::kGimbalMass_kg;
constexpr double kGimbalInertia_kgm2 = 1e-10;
constexpr double kIslandColliderRadius_m = 0.01;  // colliders that never collide
constexpr int kGroupBodies = 1;                   // collision filter groups
constexpr int kGroupGround = 2;
constexpr double kContactErp = 0.01;         // contact error reduction per step (Bullet's m_erp2)
constexpr double kSpeculativeGap_m = 1e-4;   // contacts solved from this gap on
constexpr double kAxialInertiaFloor = 1e-6;  // x m l^2, for links without an axial inertia
constexpr double kCableMinDistance = SlungPayload::kCableMinDistanceFraction;  // x length

/// The inextensible cable's limits, kCableMinDistance L <= distance <= L, solved speculatively.
/// Bullet's joint limit adds a row only once the limit is passed and then pushes the overshoot
/// (up to the approach speed times dt) back out with its error reduction (m_erp = 0.2): a line
/// jerking taut stretched past its length and rebounded at 0.2 overshoot / dt, a restitution of 0
/// to 0.2 depending on where in the step the line tightened (measured: a 1.5 m/s jerk came back
/// at 0.1 m/s, 0.4 % of the collision's energy returned). Here each row is always present and
/// asks that the step end no further than the limit: approach speed <= gap / dt (the impulse
/// stays >= 0, so a slack line still does nothing). The step then ends exactly at the length
/// and the next one stops the relative motion: a perfectly inelastic jerk, without stretch.
class CableLimitConstraint final : public btMultiBodyJointLimitConstraint {
 public:
  using btMultiBodyJointLimitConstraint::btMultiBodyJointLimitConstraint;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    const btScalar q = m_bodyA->getJointPos(m_linkA);
    setPosition(0, q - m_lowerBound);
    setPosition(1, m_upperBound - q);
    const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
    const btVector3 zero(0, 0, 0);
    for (int row = 0; row < getNumRows(); ++row) {
      btMultiBodySolverConstraint& c = rows.expandNonInitializing();
      c.m_orgConstraint = this;
      c.m_orgDofIndex = row;
      c.m_multiBodyA = m_bodyA;
      c.m_multiBodyB = m_bodyB;
      const btScalar rel_vel =
          fillMultiBodyConstraint(c, data, jacobianA(row), jacobianB(row), zero, zero, zero, zero,
                                  0, info, 0, m_maxAppliedImpulse);
      const btVector3 axis =
          (row ? -1.0 : 1.0) *
          quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_bottomVec);
      c.m_contactNormal1 = axis;
      c.m_contactNormal2 = -axis;
      c.m_relpos1CrossNormal.setZero();
      c.m_relpos2CrossNormal.setZero();
      // rel_vel is the rate toward the free side; end the step at the limit at the latest.
      c.m_rhs = (-getPosition(row) / info.m_timeStep - rel_vel) * c.m_jacDiagABInv;
      c.m_rhsPenetration = 0;
    }
  }
};

}  // namespace vehicle_bullet

/// Everything Bullet, built whole from the parameters.
struct VehicleModel::Bullet {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btCollisionShape> base_shape, link_shape, gimbal_shape, bob_sphere;
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btCollisionObject> ground;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<std::unique_ptr<btCollisionShape>> link_shapes;  ///< chain links' end spheres
  int alpha_link = 0;  ///< rod: link whose joint is the alpha hinge
  int rod_link = 0;    ///< link that carries the load (rod, last chain link, cable load)
  bool has_beta = false;
  PayloadKind kind = PayloadKind::Rod;
  PayloadMassProperties mass_props;
  std::vector<PayloadMassProperties> link_props;
  btMultiBodyJointLimitConstraint* cable_limit = nullptr;  ///< inextensible cable (in limits)
  double line_tension_N = 0.0;                             ///< cable, over the last step
  /// No ground and no constraint (a chain, a rod without its stop): the world's collision
  /// detection, islands and solver would have nothing to do, so step() steps the multibody
  /// itself (stepDirect) and the body gets no colliders (they existed only to form the island of
  /// the joint limits and to touch the ground).
  bool direct = false;
  btAlignedObjectArray<btScalar> scratch_r;  ///< stepDirect's articulated-body scratch
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;

  ~Bullet() {
    for (auto& limit : limits) world->removeMultiBodyConstraint(limit.get());
    for (auto& collider : colliders) world->removeCollisionObject(collider.get());
    if (ground) world->removeCollisionObject(ground.get());
    if (body) world->removeMultiBody(body.get());
  }
  void addMultiBody(const VehicleParams& vehicle, const PayloadParams& payload);
  void setupChain(const btVector3& hinge_from_com_B);
  void setupCable(const btVector3& hinge_from_com_B);
  /// Frees every contact manifold (and its collision algorithm) of the ground's pairs.
  void clearContacts() {
    btOverlappingPairCache* pairs = world->getBroadphase()->getOverlappingPairCache();
    pairs->cleanProxyFromPairs(ground->getBroadphaseHandle(), &dispatcher);
  }
  /// Link frames and collider transforms from the current coordinates (the world's
  /// forwardKinematics moves the links only; the colliders would stay where the last step left
  /// them, and the first contact check would see them at the origin).
  void placeColliders() {
    world->forwardKinematics();
    btAlignedObjectArray<btQuaternion> rotations;
    btAlignedObjectArray<btVector3> origins;
    body->updateCollisionObjectWorldTransforms(rotations, origins);
  }
  void addCollider(int link, btCollisionShape* shape, int group, int mask);
  void addChainColliders(const PayloadParams& payload, bool ground_enabled);
  void addGround(const GroundParams& g);
  void addColliders(const VehicleParams& vehicle, const PayloadParams& payload,
                    const GroundParams& ground);
  void stepDirect(double dt);
};

}  // namespace slungsim
