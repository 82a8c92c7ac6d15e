#pragma once
// The Bullet side of the simulation, and the only place Bullet types live (pimpl): a
// btMultiBodyDynamicsWorld (double precision) holding one btMultiBody whose floating base is the
// vehicle and whose link(s) are the slung payload:
//   - beta disabled (default): link 0 = rod+mass on a revolute joint about body y (alpha hinge);
//   - beta enabled: link 0 = massless-ish gimbal on the alpha hinge (about body y), link 1 =
//     rod+mass on a revolute joint about the gimbal's x axis (beta), both at the hinge point.
// The hinge sits `hinge_offset_m` below the vehicle CoM. Bullet's default multibody damping is
// zeroed, sleeping disabled, and each step() is exactly one internal step of dt.

#include <array>
#include <memory>
#include <optional>

#include "engine/ForceField.hpp"
#include "engine/Mixer.hpp"
#include "engine/Params.hpp"
#include "engine/RodAngles.hpp"
#include "engine/SimSample.hpp"
#include "engine/SimState.hpp"
#include "engine/SlungPayload.hpp"

namespace slungsim {

/// The ground's contact with the two bodies over the last step (zero without a ground).
struct GroundContact {
  bool vehicle_touching = false;  ///< the ground pushed the vehicle during the last step
  bool payload_touching = false;
  double vehicle_impulse_Ns = 0.0;  ///< normal impulse of the last step
  double payload_impulse_Ns = 0.0;
};

/// Radius of the payload's contact sphere at the mass centre: the bob, or 1 cm for a point mass.
inline double payloadCollisionRadius_m(const PayloadParams& payload) {
  return payload.bob_radius_m > 0 ? payload.bob_radius_m : 0.01;
}

class VehicleModel {
 public:
  VehicleModel(const VehicleParams& vehicle, const PayloadParams& payload, double gravity_m_s2,
               double dt_s, const GroundParams& ground = {});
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
  void applyRotorForces(const std::array<double, 4>& rotor_forces_N);
  /// Forces at world points on the vehicle body or on the payload link (each gives its moment
  /// about the body's centre of mass). Accumulates until the next step().
  void applyPointForces(const std::vector<PointForce>& forces);
  /// Advances exactly one physics step of dt (one Bullet internal step); clears applied forces.
  void step();

  /// Positions and velocities of the bodies in the current state. Computed once per state
  /// (the loop, the force fields and the telemetry all ask for it every tick).
  const BodyKinematics& kinematics() const;
  HingeState hinges() const;
  /// Contact with the ground during the last step.
  GroundContact groundContact() const;
  /// Absolute rod angles and rates from the current state (MODEL.md convention).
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
  VehicleParams vehicle_;
  PayloadParams payload_;
  GroundParams ground_;
  double gravity_m_s2_;
  double dt_s_;
  std::array<RotorGeometry, 4> rotors_;
  PayloadMassProperties mass_props_;
  std::unique_ptr<Bullet> bullet_;
  mutable std::optional<BodyKinematics> kinematics_;  ///< cache; reset when the state changes
};

}  // namespace slungsim
