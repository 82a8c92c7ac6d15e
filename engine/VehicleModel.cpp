#include "engine/VehicleModel.hpp"

#include "engine/BuildInfo.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/SlungPayload.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "slungsim needs Bullet in double precision");

namespace slungsim {
namespace {

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotX(double a) {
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
constexpr double kCableMinDistance = 1e-3;   // x length: the load never reaches the attachment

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

}  // namespace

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
  void addColliders(const VehicleParams& vehicle, const PayloadParams& payload,
                    const GroundParams& ground);
  void stepDirect(double dt);
};

// What btMultiBodyDynamicsWorld::stepSimulation(dt, 0, dt) does to an awake multibody without
// colliders and constraints, call for call, less the parts whose results nothing reads
// (Bullet 3.24, btMultiBodyDynamicsWorld.cpp):
//  - predictUnconstraintMotion: predictPositionsMultiDof fills the *_interpolate coordinates,
//    read only by the colliders' interpolation transforms (for continuous collision);
//  - collision detection and islands: no collision objects;
//  - solveExternalForces: forwardKinematics refreshes the links' cached world transforms, which
//    the articulated-body algorithm reads only for joint feedback (none here) and nothing of
//    ours reads (kinematics() works from the coordinates); then, kept: the constraint forces
//    cleared, gravity added to the accumulated forces (base, then each link, after ours),
//    computeAccelerationsArticulatedBodyAlgorithmMultiDof (velocities), the forces cleared;
//  - solveInternalConstraints: no constraint to solve; kept: processDeltaVeeMultiDof2 (the
//    solver's accumulated delta-v, zero);
//  - integrateMultiBodyTransforms: kept: addSplitV, stepPositionsMultiDof, substractSplitV (split
//    velocities, zero); the colliders' transforms: none.
// The calls that only add zeros are kept, so that even the sign of a zero velocity is the world's.
// tests/engine/DirectStepTest.cpp compares the two bit for bit.
void VehicleModel::Bullet::stepDirect(double dt) {
  btMultiBody& bod = *body;
  const btContactSolverInfo& info = world->getSolverInfo();
  const btVector3 gravity = world->getGravity();
  bod.clearConstraintForces();
  bod.addBaseForce(gravity * bod.getBaseMass());
  for (int j = 0; j < bod.getNumLinks(); ++j) bod.addLinkForce(j, gravity * bod.getLinkMass(j));
  bod.computeAccelerationsArticulatedBodyAlgorithmMultiDof(
      dt, scratch_r, scratch_v, scratch_m, /*isConstraintPass=*/false,
      info.m_jointFeedbackInWorldSpace, info.m_jointFeedbackInJointFrame);
  bod.clearForcesAndTorques();
  bod.processDeltaVeeMultiDof2();
  bod.addSplitV();
  bod.stepPositionsMultiDof(dt);
  bod.substractSplitV();
}

/// A link's inertia in its frame (z along the link).
btVector3 linkInertia(const PayloadMassProperties& p) {
  return btVector3(p.inertia_perp_kgm2, p.inertia_perp_kgm2, p.inertia_axial_kgm2);
}

void VehicleModel::Bullet::setupChain(const btVector3& hinge_from_com_B) {
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  for (int i = 0; i < static_cast<int>(link_props.size()); ++i) {
    const PayloadMassProperties& p = link_props[i];
    // From the parent's CoM to this joint: the attachment, or the parent link's lower end.
    const btVector3 parent_to_pivot =
        i == 0 ? hinge_from_com_B
               : btVector3(0, 0, -(link_props[i - 1].length_m - link_props[i - 1].com_distance_m));
    body->setupSpherical(i, p.link_mass_kg, linkInertia(p), i - 1, no_rotation, parent_to_pivot,
                         btVector3(0, 0, -p.com_distance_m), true);
  }
  rod_link = static_cast<int>(link_props.size()) - 1;
}

void VehicleModel::Bullet::setupCable(const btVector3& hinge_from_com_B) {
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  const PayloadMassProperties& load = link_props.front();
  body->setupSpherical(0, kGimbalMass_kg,
                       btVector3(kGimbalInertia_kgm2, kGimbalInertia_kgm2, kGimbalInertia_kgm2), -1,
                       no_rotation, hinge_from_com_B, btVector3(0, 0, 0), true);
  const double I = load.inertia_axial_kgm2;  // a sphere: the same about every axis
  body->setupPrismatic(1, load.link_mass_kg, btVector3(I, I, I), 0, no_rotation,
                       btVector3(0, 0, -1), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  rod_link = 1;
}

void VehicleModel::Bullet::addMultiBody(const VehicleParams& vehicle,
                                        const PayloadParams& payload) {
  const int n_links = kind == PayloadKind::Chain   ? static_cast<int>(link_props.size())
                      : kind == PayloadKind::Cable ? 2
                      : has_beta                   ? 2
                                                   : 1;
  body = std::make_unique<btMultiBody>(n_links, vehicle.mass_kg, toBt(vehicle.inertia_B_kgm2),
                                       /*fixedBase=*/false, /*canSleep=*/false);
  const btVector3 hinge_from_com_B(0, 0, -payload.hinge_offset_m);
  const btVector3 rod_inertia(mass_props.inertia_perp_kgm2, mass_props.inertia_perp_kgm2,
                              mass_props.inertia_axial_kgm2);
  const btVector3 pivot_to_rod_com(0, 0, -mass_props.com_distance_m);
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  if (kind == PayloadKind::Chain) {
    setupChain(hinge_from_com_B);
  } else if (kind == PayloadKind::Cable) {
    setupCable(hinge_from_com_B);
  } else if (has_beta) {
    alpha_link = 0;
    rod_link = 1;
    body->setupRevolute(
        0, kGimbalMass_kg, btVector3(kGimbalInertia_kgm2, kGimbalInertia_kgm2, kGimbalInertia_kgm2),
        -1, no_rotation, btVector3(0, 1, 0), hinge_from_com_B, btVector3(0, 0, 0), true);
    body->setupRevolute(1, mass_props.link_mass_kg, rod_inertia, 0, no_rotation, btVector3(1, 0, 0),
                        btVector3(0, 0, 0), pivot_to_rod_com, true);
  } else {
    alpha_link = rod_link = 0;
    body->setupRevolute(0, mass_props.link_mass_kg, rod_inertia, -1, no_rotation,
                        btVector3(0, 1, 0), hinge_from_com_B, pivot_to_rod_com, true);
  }
  body->finalizeMultiDof();
  // Bullet defaults to 0.04 linear and angular damping, which would silently damp the swing.
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setCanSleep(false);
  body->setMaxCoordinateVelocity(1e6);
  body->setUseGyroTerm(true);
  body->setHasSelfCollision(false);  // the vehicle never collides with its own payload
  world->addMultiBody(body.get());
  if (kind == PayloadKind::Rod && payload.alpha_limit_enabled) {
    for (int i = 0; i < n_links; ++i) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(
          body.get(), i, -payload.alpha_limit_rad, payload.alpha_limit_rad);
      world->addMultiBodyConstraint(limit.get());
      limits.push_back(std::move(limit));
    }
  }
  if (kind == PayloadKind::Cable) {
    // The inextensible line: kCableMinDistance L <= distance <= L, both unilateral. The elastic
    // line keeps only the lower bound (its upper one is far beyond any stretch).
    const double L = payload.cable.length_m;
    const double upper = payload.cable.stiffness_EA_N > 0 ? 1e6 * L : L;
    auto limit =
        std::make_unique<CableLimitConstraint>(body.get(), 1, kCableMinDistance * L, upper);
    cable_limit = limit.get();
    world->addMultiBodyConstraint(limit.get());
    limits.push_back(std::move(limit));
  }
}

// Without a ground the colliders exist only so that the constraint solver groups the body into
// an island (joint limits are solved per island); their filter mask is 0, so nothing collides.
// With a ground, the vehicle's sphere (about its CoM) and the bob's sphere (at the mass centre)
// collide with the plane and with nothing else: not with each other (filter groups, and no self
// collision), and the beta gimbal's collider keeps mask 0.
void VehicleModel::Bullet::addColliders(const VehicleParams& vehicle, const PayloadParams& payload,
                                        const GroundParams& g) {
  const int bodies = g.enabled ? kGroupBodies : 0, touches = g.enabled ? kGroupGround : 0;
  base_shape = std::make_unique<btSphereShape>(vehicle.collision_radius_m);
  gimbal_shape = std::make_unique<btSphereShape>(kIslandColliderRadius_m);
  // The rod's link frame sits at its CoM, above the bob; the cable's load link at the load.
  const double bob_offset_m =
      kind == PayloadKind::Rod ? payload.rod_length_m - mass_props.com_distance_m : 0.0;
  if (g.enabled && bob_offset_m > 0) {  // the link's frame sits at its CoM, above the bob
    bob_sphere = std::make_unique<btSphereShape>(payloadCollisionRadius_m(payload));
    auto compound = std::make_unique<btCompoundShape>();
    compound->addChildShape(
        btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -bob_offset_m)), bob_sphere.get());
    link_shape = std::move(compound);
  } else {
    link_shape = std::make_unique<btSphereShape>(g.enabled ? payloadCollisionRadius_m(payload)
                                                           : kIslandColliderRadius_m);
  }
  auto add_collider = [&](int link, btCollisionShape* shape, int group, int mask) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
    collider->setCollisionShape(shape);
    collider->setFriction(1.0);  // Bullet multiplies the two bodies' coefficients
    collider->setRestitution(1.0);
    world->addCollisionObject(collider.get(), group, mask);
    if (link < 0) {
      body->setBaseCollider(collider.get());
    } else {
      body->getLink(link).m_collider = collider.get();
    }
    colliders.push_back(std::move(collider));
  };
  add_collider(-1, base_shape.get(), bodies, touches);
  if (kind == PayloadKind::Chain) {
    // Every link touches the ground with a sphere at its lower end (the last: the load's).
    for (int i = 0; i < static_cast<int>(link_props.size()); ++i) {
      const PayloadMassProperties& p = link_props[i];
      const bool last = i == rod_link;
      const double radius =
          g.enabled ? (last ? payloadCollisionRadius_m(payload) : kIslandColliderRadius_m)
                    : kIslandColliderRadius_m;
      auto sphere = std::make_unique<btSphereShape>(radius);
      auto compound = std::make_unique<btCompoundShape>();
      compound->addChildShape(btTransform(btQuaternion::getIdentity(),
                                          btVector3(0, 0, -(p.length_m - p.com_distance_m))),
                              sphere.get());
      add_collider(i, compound.get(), bodies, touches);
      link_shapes.push_back(std::move(sphere));
      link_shapes.push_back(std::move(compound));
    }
  } else {
    if (has_beta || kind == PayloadKind::Cable) {
      add_collider(alpha_link, gimbal_shape.get(), 0, 0);
    }
    add_collider(rod_link, link_shape.get(), bodies, touches);
  }
  if (!g.enabled) return;
  ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), g.height_m);
  ground = std::make_unique<btCollisionObject>();
  ground->setCollisionShape(ground_shape.get());
  ground->setFriction(g.friction);
  ground->setRestitution(g.restitution);
  // No speculative contacts: Bullet solves a contact with a positive gap by closing the gap and
  // ignores its restitution, so the rebound would depend on where in a step the impact falls
  // (measured: e = 0.5 gave 0.22..0.55). Solved only once touching, the rebound is e v; the
  // penetration of the impact step (< v dt) is then removed gently (contact ERP 0.01 instead of
  // 0.2, whose push-out velocity would add up to 0.2 v to the rebound).
  ground->setContactProcessingThreshold(kSpeculativeGap_m);
  world->getSolverInfo().m_erp2 = kContactErp;
  world->addCollisionObject(ground.get(), kGroupGround, kGroupBodies);
}

std::unique_ptr<VehicleModel::Bullet> VehicleModel::buildBullet() const {
  auto b = std::make_unique<Bullet>();
  b->mass_props = SlungPayload::massProperties(payload_);
  b->link_props = link_props_;
  b->kind = payload_.kind;
  b->has_beta = payload_.kind == PayloadKind::Rod && payload_.beta_enabled;
  b->alpha_link = 0;
  b->world = std::make_unique<btMultiBodyDynamicsWorld>(&b->dispatcher, &b->broadphase, &b->solver,
                                                        &b->collision_config);
  b->world->setGravity(btVector3(0, 0, -gravity_m_s2_));
  b->addMultiBody(vehicle_, payload_);
  b->direct = !ground_.enabled && b->limits.empty();
  if (!b->direct) b->addColliders(vehicle_, payload_, ground_);
  return b;
}

VehicleModel::VehicleModel(const VehicleParams& vehicle, const PayloadParams& payload,
                           double gravity_m_s2, double dt_s, const GroundParams& ground)
    : vehicle_(vehicle),
      payload_(payload),
      ground_(ground),
      gravity_m_s2_(gravity_m_s2),
      dt_s_(dt_s),
      rotors_(rotorGeometry(vehicle.rotors)),
      mass_props_(SlungPayload::massProperties(payload)),
      link_props_(SlungPayload::linkMassProperties(payload)) {
  // A link without an inertia about its own axis (point masses) gets a tiny one (see the
  // header); the cable's load is a sphere, the same about every axis.
  for (PayloadMassProperties& p : link_props_) {
    const double floor = kAxialInertiaFloor * p.link_mass_kg * p.length_m * p.length_m;
    p.inertia_axial_kgm2 = std::max(p.inertia_axial_kgm2, floor);
    if (payload.kind == PayloadKind::Cable) p.inertia_perp_kgm2 = p.inertia_axial_kgm2;
  }
  if (!(vehicle.mass_kg > 0)) throw std::invalid_argument("vehicle.mass_kg must be > 0");
  if (!((vehicle.inertia_B_kgm2.array() > 0).all())) {
    throw std::invalid_argument("vehicle.inertia_kgm2 must be > 0 on every axis");
  }
  if (!(vehicle.collision_radius_m > 0)) {
    throw std::invalid_argument("vehicle.collision_radius_m must be > 0");
  }
  if (ground.enabled && (!std::isfinite(ground.height_m) || !(ground.friction >= 0) ||
                         !(ground.restitution >= 0 && ground.restitution <= 1))) {
    throw std::invalid_argument(
        "ground: height_m must be finite, friction >= 0, restitution in [0, 1]");
  }
  if (!(dt_s > 0)) throw std::invalid_argument("physics period must be > 0");
  bullet_ = buildBullet();
}

VehicleModel::~VehicleModel() = default;

void VehicleModel::setInitialState(const InitialState& s) {
  Bullet& b = *bullet_;
  auto finite = [](bool ok, const char* name) {
    if (!ok) throw std::invalid_argument(std::string(name) + " must be finite");
  };
  finite(s.p_W_m.allFinite(), "initial.position_m");
  finite(s.v_W_m_s.allFinite(), "initial.velocity_m_s");
  finite(s.w_B_rad_s.allFinite(), "initial.body_rate_rad_s");
  finite(std::isfinite(s.roll_rad), "initial.roll_rad");
  finite(std::isfinite(s.pitch_rad), "initial.pitch_rad");
  finite(std::isfinite(s.yaw_rad), "initial.yaw_rad");
  const Eigen::Quaterniond q_WB = Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(s.pitch_rad, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(s.roll_rad, Eigen::Vector3d::UnitX());
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  b.body->setBasePos(toBt(s.p_W_m));
  const Eigen::Quaterniond q_BW = q_WB.conjugate();
  b.body->setWorldToBaseRot(btQuaternion(q_BW.x(), q_BW.y(), q_BW.z(), q_BW.w()));
  b.body->setBaseVel(toBt(s.v_W_m_s));
  const Eigen::Vector3d w_W = R_WB * s.w_B_rad_s;
  b.body->setBaseOmega(toBt(w_W));

  if (payload_.kind == PayloadKind::Rod) {
    const HingeState h = hingeStateFor(s, payload_, R_WB, w_W);
    b.body->setJointPos(b.alpha_link, h.alpha_q_rad);
    b.body->setJointVel(b.alpha_link, h.alpha_qd_rad_s);
    if (b.has_beta) {
      b.body->setJointPos(b.rod_link, h.beta_q_rad);
      b.body->setJointVel(b.rod_link, h.beta_qd_rad_s);
    }
  } else {
    // Chain and cable start straight along the requested direction, turning as one.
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
    } else {
      const double L = payload_.cable.length_m;
      const double distance = s.load_distance_m > 0 ? s.load_distance_m : L;
      if (!(distance <= L) || !(distance >= kCableMinDistance * L)) {
        throw std::invalid_argument("initial.load_distance_m must be in (0, payload.length_m = " +
                                    std::to_string(L) + "], got " + std::to_string(distance));
      }
      b.body->setJointPos(1, distance);
      b.body->setJointVel(1, 0.0);
    }
  }
  b.body->clearForcesAndTorques();
  b.placeColliders();
  kinematics_valid_ = false;
}

MultibodyState VehicleModel::state() const {
  const btMultiBody& body = *bullet_->body;
  MultibodyState s;
  s.base_position_W_m = toEigen(body.getBasePos());
  const btQuaternion& q = body.getWorldToBaseRot();
  s.base_rotation_BW_xyzw = Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
  s.base_velocity_W_m_s = toEigen(body.getBaseVel());
  s.base_angular_velocity_W_rad_s = toEigen(body.getBaseOmega());
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btScalar* q = body.getJointPosMultiDof(i);
    const btScalar* qd = body.getJointVelMultiDof(i);
    const int positions = body.getLink(i).m_posVarCount, velocities = body.getLink(i).m_dofCount;
    s.joint_positions.insert(s.joint_positions.end(), q, q + positions);
    s.joint_velocities.insert(s.joint_velocities.end(), qd, qd + velocities);
  }
  s.line_tension_N = bullet_->line_tension_N;
  return s;
}

void VehicleModel::setState(const MultibodyState& s) {
  const btMultiBody& model = *bullet_->body;
  const auto positions = static_cast<std::size_t>(model.getNumPosVars());
  const auto velocities = static_cast<std::size_t>(model.getNumDofs());
  if (s.joint_positions.size() != positions || s.joint_velocities.size() != velocities) {
    throw std::invalid_argument(
        "state has " + std::to_string(s.joint_positions.size()) + " joint positions and " +
        std::to_string(s.joint_velocities.size()) + " joint velocities; this model has " +
        std::to_string(positions) + " and " + std::to_string(velocities));
  }
  // Contacts keep state of their own in Bullet (persistent manifolds: cached points and applied
  // impulses). It is not part of MultibodyState, so with a ground the caches are emptied, as in
  // a fresh model: the collision algorithms and their manifolds are freed and rebuilt by the next
  // step. (Measured: the continuation also equals the uninterrupted run bit for bit, resting,
  // rolling and bouncing: Bullet 3.24 does not warm-start multibody contacts from them;
  // tests/engine/GroundContactTest.cpp.)
  if (bullet_->ground) bullet_->clearContacts();
  Bullet& b = *bullet_;
  const Eigen::Vector4d& q = s.base_rotation_BW_xyzw;
  b.body->setBasePos(toBt(s.base_position_W_m));
  b.body->setWorldToBaseRot(btQuaternion(q[0], q[1], q[2], q[3]));
  b.body->setBaseVel(toBt(s.base_velocity_W_m_s));
  b.body->setBaseOmega(toBt(s.base_angular_velocity_W_rad_s));
  std::size_t next_q = 0, next_qd = 0;
  for (int i = 0; i < b.body->getNumLinks(); ++i) {
    b.body->setJointPosMultiDof(i, s.joint_positions.data() + next_q);
    b.body->setJointVelMultiDof(i, s.joint_velocities.data() + next_qd);
    next_q += static_cast<std::size_t>(b.body->getLink(i).m_posVarCount);
    next_qd += static_cast<std::size_t>(b.body->getLink(i).m_dofCount);
  }
  b.line_tension_N = s.line_tension_N;
  b.body->clearForcesAndTorques();
  b.placeColliders();
  kinematics_valid_ = false;
}

void VehicleModel::applyRotorForces(const std::array<double, 4>& f) {
  Bullet& b = *bullet_;
  const Eigen::Matrix3d& R_WB = kinematics().R_WB;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero(), torque_W = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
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
  const Bullet& b = *bullet_;
  if (!b.ground) return c;
  const btCollisionObject* vehicle = b.body->getBaseCollider();
  const int n = b.dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = b.dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* other = manifold->getBody0() == b.ground.get()   ? manifold->getBody1()
                                     : manifold->getBody1() == b.ground.get() ? manifold->getBody0()
                                                                              : nullptr;
    double impulse = 0.0;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      impulse += manifold->getContactPoint(p).getAppliedImpulse();
    }
    if (other == vehicle) {
      c.vehicle_impulse_Ns += impulse;
    } else if (other != nullptr) {  // the load, or (chain) any link's end
      c.payload_impulse_Ns += impulse;
    }
  }
  c.vehicle_touching = c.vehicle_impulse_Ns > 0;
  c.payload_touching = c.payload_impulse_Ns > 0;
  return c;
}

void VehicleModel::applyPointForces(const std::vector<PointForce>& forces) {
  if (forces.empty()) return;
  Bullet& b = *bullet_;
  const BodyKinematics& k = kinematics();  // once for all forces of this tick
  auto on_vehicle = [&](const Eigen::Vector3d& point_W, const Eigen::Vector3d& force_W) {
    b.body->addBaseForce(toBt(force_W));
    b.body->addBaseTorque(toBt((point_W - k.p_vehicle_W).cross(force_W)));
  };
  for (const PointForce& pf : forces) {
    const int link = pf.body - payloadLinkBody(0);
    if (pf.body == kVehicleBody) {
      on_vehicle(pf.point_W, pf.force_W);
    } else if (link < 0 || link >= static_cast<int>(k.links.size())) {
      throw std::out_of_range("a force on body " + std::to_string(pf.body) +
                              ", which this model does not have");
    } else if (b.kind == PayloadKind::Rod) {
      const Eigen::Vector3d link_com_W =
          k.p_hinge_W + k.links[0].dir_W * bullet_->mass_props.com_distance_m;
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
    const double m_reduced = m_load * vehicle_.mass_kg / (m_load + vehicle_.mass_kg);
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

Eigen::Quaterniond VehicleModel::attitude_WB() const {
  const btQuaternion q_BW = bullet_->body->getWorldToBaseRot();
  return Eigen::Quaterniond(q_BW.w(), q_BW.x(), q_BW.y(), q_BW.z()).conjugate().normalized();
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
  k.R_WB = R_WB;
  k.p_vehicle_W = toEigen(b.body->getBasePos());
  k.v_vehicle_W = toEigen(b.body->getBaseVel());
  const Eigen::Vector3d w_W = toEigen(b.body->getBaseOmega());
  k.w_B = R_WB.transpose() * w_W;
  k.p_hinge_W = k.p_vehicle_W + R_WB * Eigen::Vector3d(0, 0, -payload_.hinge_offset_m);
  const Eigen::Vector3d v_hinge_W = k.v_vehicle_W + w_W.cross(k.p_hinge_W - k.p_vehicle_W);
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
  rod.p_top_W = k.p_hinge_W;
  rod.v_top_W = v_hinge_W;
  rod.p_mid_W = k.p_hinge_W + 0.5 * l * rod.dir_W;
  rod.v_mid_W = v_hinge_W + w_rod_W.cross(0.5 * l * rod.dir_W);
  rod.p_end_W = k.p_hinge_W + l * rod.dir_W;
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
  Eigen::Matrix3d R_parent = k.R_WB;
  Eigen::Vector3d w_parent = w_W, p_top = k.p_hinge_W, v_top = v_hinge_W;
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

// BuildInfo's Bullet version lives here: this is the one file that includes Bullet.
int bulletVersion() {
  return btGetVersion();
}

}  // namespace slungsim
