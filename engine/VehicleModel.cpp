#include "engine/VehicleModel.hpp"

#include "engine/BuildInfo.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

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
constexpr double kContactErp = 0.01;        // contact error reduction per step (Bullet's m_erp2)
constexpr double kSpeculativeGap_m = 1e-4;  // contacts solved from this gap on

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
  int alpha_link = 0;  ///< link whose joint is the alpha hinge
  int rod_link = 0;    ///< link that carries the rod and mass
  bool has_beta = false;
  PayloadMassProperties mass_props;

  ~Bullet() {
    for (auto& limit : limits) world->removeMultiBodyConstraint(limit.get());
    for (auto& collider : colliders) world->removeCollisionObject(collider.get());
    if (ground) world->removeCollisionObject(ground.get());
    if (body) world->removeMultiBody(body.get());
  }
  void addMultiBody(const VehicleParams& vehicle, const PayloadParams& payload);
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
};

void VehicleModel::Bullet::addMultiBody(const VehicleParams& vehicle,
                                        const PayloadParams& payload) {
  const int n_links = has_beta ? 2 : 1;
  body = std::make_unique<btMultiBody>(n_links, vehicle.mass_kg, toBt(vehicle.inertia_B_kgm2),
                                       /*fixedBase=*/false, /*canSleep=*/false);
  const btVector3 hinge_from_com_B(0, 0, -payload.hinge_offset_m);
  const btVector3 rod_inertia(mass_props.inertia_perp_kgm2, mass_props.inertia_perp_kgm2,
                              mass_props.inertia_axial_kgm2);
  const btVector3 pivot_to_rod_com(0, 0, -mass_props.com_distance_m);
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  if (has_beta) {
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
  if (payload.alpha_limit_enabled) {
    for (int i = 0; i < n_links; ++i) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(
          body.get(), i, -payload.alpha_limit_rad, payload.alpha_limit_rad);
      world->addMultiBodyConstraint(limit.get());
      limits.push_back(std::move(limit));
    }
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
  const double bob_offset_m = payload.rod_length_m - mass_props.com_distance_m;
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
  if (has_beta) add_collider(alpha_link, gimbal_shape.get(), 0, 0);
  add_collider(rod_link, link_shape.get(), bodies, touches);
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
  b->has_beta = payload_.beta_enabled;
  b->world = std::make_unique<btMultiBodyDynamicsWorld>(&b->dispatcher, &b->broadphase, &b->solver,
                                                        &b->collision_config);
  b->world->setGravity(btVector3(0, 0, -gravity_m_s2_));
  b->addMultiBody(vehicle_, payload_);
  b->addColliders(vehicle_, payload_, ground_);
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
      mass_props_(SlungPayload::massProperties(payload)) {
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

  const HingeState h = hingeStateFor(s, payload_, R_WB, w_W);
  b.body->setJointPos(b.alpha_link, h.alpha_q_rad);
  b.body->setJointVel(b.alpha_link, h.alpha_qd_rad_s);
  if (b.has_beta) {
    b.body->setJointPos(b.rod_link, h.beta_q_rad);
    b.body->setJointVel(b.rod_link, h.beta_qd_rad_s);
  }
  b.body->clearForcesAndTorques();
  b.placeColliders();
  kinematics_.reset();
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
    s.joint_position_rad.push_back(body.getJointPos(i));
    s.joint_velocity_rad_s.push_back(body.getJointVel(i));
  }
  return s;
}

void VehicleModel::setState(const MultibodyState& s) {
  const auto links = static_cast<std::size_t>(bullet_->body->getNumLinks());
  if (s.joint_position_rad.size() != links || s.joint_velocity_rad_s.size() != links) {
    throw std::invalid_argument(
        "state has " + std::to_string(s.joint_position_rad.size()) + " joint positions and " +
        std::to_string(s.joint_velocity_rad_s.size()) + " joint velocities; this model has " +
        std::to_string(links) + " joints");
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
  for (std::size_t i = 0; i < links; ++i) {
    b.body->setJointPos(static_cast<int>(i), s.joint_position_rad[i]);
    b.body->setJointVel(static_cast<int>(i), s.joint_velocity_rad_s[i]);
  }
  b.body->clearForcesAndTorques();
  b.placeColliders();
  kinematics_.reset();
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
  const btCollisionObject* load = b.body->getLink(b.rod_link).m_collider;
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
    if (other == vehicle) c.vehicle_impulse_Ns += impulse;
    if (other == load) c.payload_impulse_Ns += impulse;
  }
  c.vehicle_touching = c.vehicle_impulse_Ns > 0;
  c.payload_touching = c.payload_impulse_Ns > 0;
  return c;
}

void VehicleModel::applyPointForces(const std::vector<PointForce>& forces) {
  if (forces.empty()) return;
  Bullet& b = *bullet_;
  const BodyKinematics& k = kinematics();  // once for all forces of this tick
  const Eigen::Vector3d link_com_W = k.p_hinge_W + k.rod_dir_W * bullet_->mass_props.com_distance_m;
  for (const PointForce& pf : forces) {
    if (pf.body == BodyId::Vehicle) {
      b.body->addBaseForce(toBt(pf.force_W));
      b.body->addBaseTorque(toBt((pf.point_W - k.p_vehicle_W).cross(pf.force_W)));
    } else {
      b.body->addLinkForce(b.rod_link, toBt(pf.force_W));
      b.body->addLinkTorque(b.rod_link, toBt((pf.point_W - link_com_W).cross(pf.force_W)));
    }
  }
}

void VehicleModel::step() {
  Bullet& b = *bullet_;
  if (payload_.bearing_friction_Nm_s > 0) {
    for (int i = 0; i < b.body->getNumLinks(); ++i) {
      b.body->addJointTorque(i, -payload_.bearing_friction_Nm_s * b.body->getJointVel(i));
    }
  }
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  b.world->stepSimulation(dt_s_, 0, dt_s_);
  kinematics_.reset();
}

Eigen::Quaterniond VehicleModel::attitude_WB() const {
  const btQuaternion q_BW = bullet_->body->getWorldToBaseRot();
  return Eigen::Quaterniond(q_BW.w(), q_BW.x(), q_BW.y(), q_BW.z()).conjugate().normalized();
}

HingeState VehicleModel::hinges() const {
  const Bullet& b = *bullet_;
  HingeState h;
  h.alpha_q_rad = b.body->getJointPos(b.alpha_link);
  h.alpha_qd_rad_s = b.body->getJointVel(b.alpha_link);
  if (b.has_beta) {
    h.beta_q_rad = b.body->getJointPos(b.rod_link);
    h.beta_qd_rad_s = b.body->getJointVel(b.rod_link);
  }
  return h;
}

const BodyKinematics& VehicleModel::kinematics() const {
  if (kinematics_) return *kinematics_;
  const Bullet& b = *bullet_;
  BodyKinematics& k = kinematics_.emplace();
  const Eigen::Matrix3d R_WB = attitude_WB().toRotationMatrix();
  k.R_WB = R_WB;
  k.p_vehicle_W = toEigen(b.body->getBasePos());
  k.v_vehicle_W = toEigen(b.body->getBaseVel());
  const Eigen::Vector3d w_W = toEigen(b.body->getBaseOmega());
  k.w_B = R_WB.transpose() * w_W;
  const HingeState h = hinges();
  const Eigen::Matrix3d R_WG = R_WB * rotY(h.alpha_q_rad);  // gimbal (or rod) frame
  const Eigen::Matrix3d R_WL = b.has_beta ? Eigen::Matrix3d(R_WG * rotX(h.beta_q_rad)) : R_WG;
  Eigen::Vector3d w_rod_W = w_W + R_WB.col(1) * h.alpha_qd_rad_s;
  if (b.has_beta) w_rod_W += R_WG.col(0) * h.beta_qd_rad_s;
  const double l = payload_.rod_length_m;
  k.rod_length_m = l;
  k.rod_dir_W = -R_WL.col(2);
  k.p_hinge_W = k.p_vehicle_W + R_WB * Eigen::Vector3d(0, 0, -payload_.hinge_offset_m);
  const Eigen::Vector3d v_hinge_W = k.v_vehicle_W + w_W.cross(k.p_hinge_W - k.p_vehicle_W);
  k.p_rod_mid_W = k.p_hinge_W + 0.5 * l * k.rod_dir_W;
  k.v_rod_mid_W = v_hinge_W + w_rod_W.cross(0.5 * l * k.rod_dir_W);
  k.p_mass_W = k.p_hinge_W + l * k.rod_dir_W;
  k.v_mass_W = v_hinge_W + w_rod_W.cross(l * k.rod_dir_W);
  k.w_rod_W = w_rod_W;
  return k;
}

// BuildInfo's Bullet version lives here: this is the one file that includes Bullet.
int bulletVersion() {
  return btGetVersion();
}

}  // namespace slungsim
