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

#include "engine/MultibodyCoordinates.hpp"
#include "engine/SlungPayload.hpp"
#include "engine/VehicleModel.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "slungsim needs Bullet in double precision");

namespace slungsim {
namespace vehicle_bullet {

using multibody::toBt;
using multibody::toEigen;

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

/// A joint's limits lower <= q <= upper, solved speculatively: the inextensible cable's
/// (kCableMinDistance L <= distance <= L) and, on the world path, the rod's hinge stop.
/// Bullet's joint limit adds a row only once the limit is passed and then pushes the overshoot
/// (up to the approach speed times dt) back out with its error reduction (m_erp = 0.2): a line
/// jerking taut stretched past its length and rebounded at 0.2 overshoot / dt, a restitution of 0
/// to 0.2 depending on where in the step the line tightened (measured: a 1.5 m/s jerk came back
/// at 0.1 m/s, 0.4 % of the collision's energy returned). Here each row is always present and
/// asks that the step end no further than the limit: approach speed <= gap / dt (the impulse
/// stays >= 0, so a slack line or a free hinge still does nothing). The step then ends exactly at
/// the limit and the next one stops the relative motion: a perfectly inelastic stop, without
/// overshoot. The direct step solves the same rows itself (VehicleModel::Bullet::solveStops).
class SpeculativeJointLimit final : public btMultiBodyJointLimitConstraint {
 public:
  using btMultiBodyJointLimitConstraint::btMultiBodyJointLimitConstraint;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
};

/// One revolute joint's stop on the direct path: lower_rad <= q <= upper_rad, the rows of
/// SpeculativeJointLimit solved without the world (VehicleModel::Bullet::solveStops).
struct JointStop {
  int link = 0;
  double lower_rad = 0.0, upper_rad = 0.0;
};

}  // namespace vehicle_bullet

/// Everything Bullet, built whole from the parameters.
struct VehicleModel::Bullet {
  /// Pools of 64 manifolds and algorithms instead of Bullet's 4096 (a body has at most a
  /// contact per link with the ground; past a pool Bullet allocates from the heap): the default
  /// pools were zeroed at every model's construction, a third of a short run's start-up.
  static btDefaultCollisionConstructionInfo smallPools() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 64;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
    return info;
  }
  btDefaultCollisionConfiguration collision_config{smallPools()};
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
  std::vector<vehicle_bullet::JointStop>
      stops;                    ///< the rod's hinge stops on the direct path (else in limits)
  double line_tension_N = 0.0;  ///< cable, over the last step
  /// No ground and no cable (a chain, a rod with or without its stop): the world's collision
  /// detection and islands would have nothing to do and its solver at most the rod's stops, so
  /// step() steps the multibody itself (stepDirect, solving the stops in solveStops) and the
  /// body gets no colliders (they existed only to form the island of the joint limits and to
  /// touch the ground).
  bool direct = false;
  bool bullet_stop_limit = false;            ///< HingeStopModel::BulletJointLimit (world path)
  btAlignedObjectArray<btScalar> scratch_r;  ///< stepDirect's articulated-body scratch
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  std::vector<btScalar> stop_unit, stop_response;  ///< solveStops: per stop, 6 + dofs each

  ~Bullet() {
    for (auto& limit : limits) world->removeMultiBodyConstraint(limit.get());
    for (auto& collider : colliders) world->removeCollisionObject(collider.get());
    if (ground) world->removeCollisionObject(ground.get());
    if (body) world->removeMultiBody(body.get());
  }
  void addMultiBody(const VehicleParams& vehicle, const PayloadParams& payload);
  void setupChain(const btVector3& hinge_from_com_B);
  void setupCable(const btVector3& hinge_from_com_B);
  void addRodStops(const PayloadParams& payload, int n_links);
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
  /// The speculative stop rows of every JointStop on the velocities after the forces: each
  /// step ends within its limits, a stop that is not reached costs nothing and changes nothing.
  void solveStops(double dt);
};

}  // namespace slungsim
