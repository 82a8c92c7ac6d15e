// Builds VehicleModel's Bullet world from the parameters: the multibody by payload kind, its
// colliders and the ground, the limits; and the direct step of a body without the world.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include "engine/BuildInfo.hpp"

#include "engine/VehicleModelBullet.hpp"

namespace slungsim {

using namespace vehicle_bullet;  // the private helpers of VehicleModel*.cpp

// What btMultiBodyDynamicsWorld::stepSimulation(dt, 0, dt) does to an awake multibody without
// colliders and constraints (but the rod's stops), call for call, less the parts whose results
// nothing reads (Bullet 3.24, btMultiBodyDynamicsWorld.cpp):
//  - predictUnconstraintMotion: predictPositionsMultiDof fills the *_interpolate coordinates,
//    read only by the colliders' interpolation transforms (for continuous collision);
//  - collision detection and islands: no collision objects;
//  - solveExternalForces: forwardKinematics refreshes the links' cached world transforms, which
//    the articulated-body algorithm reads only for joint feedback (none here) and nothing of
//    ours reads (kinematics() works from the coordinates); then, kept: the constraint forces
//    cleared, gravity added to the accumulated forces (base, then each link, after ours),
//    computeAccelerationsArticulatedBodyAlgorithmMultiDof (velocities), the forces cleared;
//  - solveInternalConstraints: no constraint but the rod's stops, which solveStops solves (and
//    leaves alone while the free motion stays within them); kept: processDeltaVeeMultiDof2 (the
//    solver's accumulated delta-v: the stops' impulses, else zero);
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
  if (!stops.empty()) solveStops(dt);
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
  if (kind == PayloadKind::Rod && payload.alpha_limit_enabled) addRodStops(payload, n_links);
  if (kind == PayloadKind::Cable) {
    // The inextensible line: kCableMinDistance L <= distance <= L, both unilateral. The elastic
    // line keeps only the lower bound (its upper one is far beyond any stretch).
    const double L = payload.cable.length_m;
    const double upper = payload.cable.stiffness_EA_N > 0 ? 1e6 * L : L;
    auto limit =
        std::make_unique<SpeculativeJointLimit>(body.get(), 1, kCableMinDistance * L, upper);
    cable_limit = limit.get();
    world->addMultiBodyConstraint(limit.get());
    limits.push_back(std::move(limit));
  }
}

// The stop on each hinge (alpha, and beta when enabled): solved by the direct step, or by the
// world's solver as the same speculative rows when a ground needs the world (or as Bullet's
// own joint limit, HingeStopModel::BulletJointLimit).
void VehicleModel::Bullet::addRodStops(const PayloadParams& payload, int n_links) {
  for (int i = 0; i < n_links; ++i) {
    const double lower = -payload.alpha_limit_rad, upper = payload.alpha_limit_rad;
    if (direct) {
      stops.push_back({i, lower, upper});
      continue;
    }
    std::unique_ptr<btMultiBodyJointLimitConstraint> limit =
        bullet_stop_limit
            ? std::make_unique<btMultiBodyJointLimitConstraint>(body.get(), i, lower, upper)
            : std::make_unique<SpeculativeJointLimit>(body.get(), i, lower, upper);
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
  addCollider(-1, base_shape.get(), bodies, touches);
  if (kind == PayloadKind::Chain) {
    addChainColliders(payload, g.enabled);
  } else {
    if (has_beta || kind == PayloadKind::Cable) {
      addCollider(alpha_link, gimbal_shape.get(), 0, 0);
    }
    addCollider(rod_link, link_shape.get(), bodies, touches);
  }
  if (g.enabled) addGround(g);
}

void VehicleModel::Bullet::addCollider(int link, btCollisionShape* shape, int group, int mask) {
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
}

// Every link touches the ground with a sphere at its lower end (the last: the load's).
void VehicleModel::Bullet::addChainColliders(const PayloadParams& payload, bool ground_enabled) {
  const int bodies = ground_enabled ? kGroupBodies : 0;
  const int touches = ground_enabled ? kGroupGround : 0;
  for (int i = 0; i < static_cast<int>(link_props.size()); ++i) {
    const PayloadMassProperties& p = link_props[i];
    const bool last = i == rod_link;
    const double radius =
        ground_enabled && last ? payloadCollisionRadius_m(payload) : kIslandColliderRadius_m;
    auto sphere = std::make_unique<btSphereShape>(radius);
    auto compound = std::make_unique<btCompoundShape>();
    compound->addChildShape(
        btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -(p.length_m - p.com_distance_m))),
        sphere.get());
    addCollider(i, compound.get(), bodies, touches);
    link_shapes.push_back(std::move(sphere));
    link_shapes.push_back(std::move(compound));
  }
}

void VehicleModel::Bullet::addGround(const GroundParams& g) {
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
  const bool bullet_limit = stop_model_ == HingeStopModel::BulletJointLimit &&
                            payload_.kind == PayloadKind::Rod && payload_.alpha_limit_enabled;
  b->direct = !ground_.enabled && payload_.kind != PayloadKind::Cable && !bullet_limit;
  b->bullet_stop_limit = bullet_limit;
  b->addMultiBody(vehicle_, payload_);
  if (!b->direct) b->addColliders(vehicle_, payload_, ground_);
  return b;
}

VehicleModel::VehicleModel(const VehicleParams& vehicle, const PayloadParams& payload,
                           double gravity_m_s2, double dt_s, const GroundParams& ground,
                           HingeStopModel stop_model)
    : vehicle_(vehicle),
      payload_(payload),
      ground_(ground),
      stop_model_(stop_model),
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
  if (!(vehicle.mass_kg > 0)) throw std::invalid_argument("VehicleParams::mass_kg must be > 0");
  if (!((vehicle.inertia_B_kgm2.array() > 0).all())) {
    throw std::invalid_argument("VehicleParams::inertia_B_kgm2 must be > 0 on every axis");
  }
  if (!(vehicle.collision_radius_m > 0)) {
    throw std::invalid_argument("VehicleParams::collision_radius_m must be > 0");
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

// BuildInfo's Bullet version lives here, with the other files that include Bullet.
int bulletVersion() {
  return btGetVersion();
}

}  // namespace slungsim
