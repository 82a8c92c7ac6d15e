#pragma once
// The Bullet side of the simulation, and the only place Bullet types live (pimpl): a
// btMultiBodyDynamicsWorld (double precision) holding one btMultiBody whose floating base is the
// vehicle and whose links are the payload (engine/SlungPayload.hpp), by payload.kind:
//   - rod, beta disabled (default): link 0 = rod+mass on a revolute joint about body y (alpha);
//   - rod, beta enabled: link 0 = massless-ish gimbal on the alpha hinge (about body y), link 1 =
//     rod+mass on a revolute joint about the gimbal's x axis (beta), both at the hinge point;
//   - chain: link i = chain link i on a spherical joint at the lower end of link i-1 (the first
//     at the attachment), each with its mass, centre of mass and inertia;
//   - cable: link 0 = massless-ish direction link on a spherical joint at the attachment, link 1
//     = the load on a prismatic joint along it (its coordinate is the attachment-to-load
//     distance). Inextensible: a joint-limit constraint keeps the distance <= the length, a
//     unilateral constraint whose impulse is the tension; elastic: a tension-only spring-damper
//     on that joint. Slack, the load flies free.
// A link whose inertia about its own axis is zero (point masses) gets a tiny one (1e-6 m l^2):
// the spherical joint needs an invertible inertia, and nothing turns a link about its own axis.
// The attachment sits `hinge_offset_m` below the vehicle CoM. Bullet's default multibody
// damping is zeroed, sleeping disabled, and each step() is exactly one internal step of dt.

#include <array>
#include <memory>
#include <vector>

#include "engine/ForceField.hpp"
#include "engine/Mixer.hpp"
#include "engine/Params.hpp"
#include "engine/RodAngles.hpp"
#include "engine/SimSample.hpp"
#include "engine/SimState.hpp"
#include "engine/SlungPayload.hpp"

namespace slungsim {

/// The ground's contact with the bodies over the last step (zero without a ground).
struct GroundContact {
  bool vehicle_touching = false;    ///< the ground pushed the vehicle during the last step
  bool payload_touching = false;    ///< ... any payload link
  double vehicle_impulse_Ns = 0.0;  ///< normal impulse of the last step
  double payload_impulse_Ns = 0.0;  ///< all payload links together
  /// Per payload link, top to bottom as BodyKinematics::links: the normal impulse of the last
  /// step on the sphere at its lower end (the rod's bob, a chain link's end, the cable's load).
  std::vector<double> link_impulse_Ns;
  bool linkTouching(std::size_t link) const { return link_impulse_Ns[link] > 0; }
};

/// Radius of the payload's contact sphere at the mass centre: the bob, or 1 cm for a point mass.
inline double payloadCollisionRadius_m(const PayloadParams& payload) {
  return payload.bob_radius_m > 0 ? payload.bob_radius_m : 0.01;
}

/// How the rod's hinge stop (PayloadParams::alpha_limit_*) is solved.
enum class HingeStopModel {
  /// Speculatively: each step ends at the stop at the latest and the next stops the relative
  /// motion, a perfectly inelastic impact without overshoot (engine/VehicleModelStop.cpp).
  /// Stepped directly without a ground, by the world's solver with one.
  Speculative,
  /// Bullet's own joint limit on the world path, the model before the speculative stop: a row
  /// only once the stop is passed, the overshoot pushed back at 0.2 of it per step. Kept for the
  /// comparison (tests/engine/HingeStopTest.cpp, bench/mujoco_peer_bench.cpp).
  BulletJointLimit,
};

class VehicleModel {
 public:
  VehicleModel(const VehicleParams& vehicle, const PayloadParams& payload, double gravity_m_s2,
               double dt_s, const GroundParams& ground = {},
               HingeStopModel stop_model = HingeStopModel::Speculative);
  ~VehicleModel();
  VehicleModel(const VehicleModel&) = delete;
  VehicleModel& operator=(const VehicleModel&) = delete;

  /// Places the vehicle and sets the hinge angles so the rod has the requested ABSOLUTE angles
  /// (alpha in world x-z, beta in world y-z) and rates, exactly, for any attitude and body rate
  /// (engine/RodAngles.hpp). Throws std::invalid_argument naming the fields for a non-finite
  /// state or a rod state that cannot be realised (e.g. beta != 0 without the beta joint).
  void setInitialState(const InitialState& initial);

  /// The generalised coordinates exactly as Bullet stores them, and their exact restore (the
  /// kinematics, colliders and joint caches are recomputed as a step would).
  MultibodyState state() const;
  /// Throws std::invalid_argument when the joint count does not match this model. With a ground
  /// the contact caches (persistent manifolds and their cached impulses) are emptied first, as
  /// in a fresh model, whichever model the state came from. Measured: such a continuation equals
  /// the uninterrupted one bit for bit, in contact too (README, "SimState and contacts").
  void setState(const MultibodyState& state);

  /// Rotor forces along their thrust axes at the rotor positions (the layout of
  /// VehicleParams::rotors) plus each rotor's reaction torque about its axis.
  /// Accumulates until the next step().
  void applyRotorForces(const RotorValues& rotor_forces_N);
  /// Forces at world points on indexed bodies (ForceField.hpp: the vehicle, or a payload link),
  /// each with its moment about that body's centre of mass; a force on the cable's massless
  /// line is shared by its ends (the load and, at the attachment, the vehicle) in proportion to
  /// where it acts. Accumulates until the next step().
  void applyPointForces(const std::vector<PointForce>& forces);
  /// Advances exactly one physics step of dt (one Bullet internal step); clears applied forces.
  void step();

  /// Positions and velocities of the bodies in the current state. Computed once per state
  /// (the loop, the force fields and the telemetry all ask for it every tick).
  const BodyKinematics& kinematics() const;
  HingeState hinges() const;
  /// The vehicle's position, velocity and angular velocity (world frame) read straight from the
  /// coordinates, and whether every coordinate and rate is finite: what the loop's divergence
  /// check needs every tick, without computing the kinematics.
  struct BaseMotion {
    Eigen::Vector3d p_W, v_W, w_W;
    bool finite = true;
  };
  BaseMotion baseMotion() const;
  /// Contact with the ground during the last step.
  GroundContact groundContact() const;
  /// The same into `contact`, reusing its storage (the loop asks every tick).
  void groundContact(GroundContact& contact) const;
  /// The cable's pull at the attachment over the last step (>= 0; 0 for the other kinds).
  double lineTension_N() const;
  /// The cable is taut: it pulled over the last step, or the load is at the line's length (to
  /// 1e-9 relative). Always true for the other kinds. Read from the coordinates directly.
  bool lineTaut() const;
  /// Absolute angles and rates of the payload's direction at the attachment (MODEL.md).
  void rodAngles(double& alpha_rad, double& alpha_rate_rad_s, double& beta_rad,
                 double& beta_rate_rad_s) const;
  Eigen::Quaterniond attitude_WB() const;
  /// Total linear momentum of vehicle + payload, world frame [kg m/s].
  Eigen::Vector3d linearMomentum_W() const;
  /// Kinetic + potential energy [J] (potential relative to z = 0).
  double mechanicalEnergy_J() const;

  const VehicleParams& vehicleParams() const { return vehicle_; }
  const PayloadParams& payloadParams() const { return payload_; }
  static constexpr double kGimbalMass_kg = 1e-6;  ///< the beta gimbal is (almost) massless

 private:
  struct Bullet;
  std::unique_ptr<Bullet> buildBullet() const;
  void setInitialHinges(const InitialState& s, const Eigen::Matrix3d& R_WB,
                        const Eigen::Vector3d& w_W);
  void setInitialLine(const InitialState& s, const Eigen::Matrix3d& R_WB,
                      const Eigen::Vector3d& w_W);
  VehicleParams vehicle_;
  PayloadParams payload_;
  GroundParams ground_;
  HingeStopModel stop_model_;
  double gravity_m_s2_;
  double dt_s_;
  std::array<RotorGeometry, kRotorCount> rotors_;
  PayloadMassProperties mass_props_;
  std::vector<PayloadMassProperties> link_props_;  ///< per payload link (SlungPayload)
  std::unique_ptr<Bullet> bullet_;
  void computeKinematics(BodyKinematics& k) const;
  Eigen::Vector3d linkMomentum_W(const BodyKinematics& k) const;
  double linkEnergy_J(const BodyKinematics& k) const;
  void chainOrCableKinematics(BodyKinematics& k, const Eigen::Vector3d& w_W,
                              const Eigen::Vector3d& v_hinge_W) const;
  mutable BodyKinematics kinematics_;  ///< cache, valid while kinematics_valid_
  mutable bool kinematics_valid_ = false;
};

}  // namespace slungsim
