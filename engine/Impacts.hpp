#pragma once
// The crash rule (README, "Exit codes": crashed): any body that meets the ground or another body
// faster than its limit ends the run.
//
// Bodies and their contact spheres: the vehicle (vehicle.collision_radius_m about its CoM) and
// one sphere at the lower end of each payload link (the rod's bob, each chain link's end, the
// cable's load; the load's radius is payloadCollisionRadius_m). Pairs:
//   - each of them with the ground (when enabled): Bullet's contact, touching while the ground
//     pushes it (a normal impulse > 0 over the step);
//   - the vehicle with the load: their spheres overlap. Bullet does not collide the multibody
//     with itself, so this pair is geometry only: it is judged, not solved (a cable's load still
//     passes into the vehicle until the line's minimum distance holds it).
// An impact is the onset of a contact: a pair found touching that was not touching before (at
// the start: the ground pairs not touching, the vehicle and the load touching if their spheres
// overlap, so a start in contact is not an impact). Its speed is the pair's closing speed along
// the contact normal in the first state found in contact, before any solver has acted on it:
// the ground pushes a body in the step that starts from the first state in which it penetrates
// (no speculative contact), and the vehicle and the load are never solved. For the ground that
// is -v_z of the sphere's centre (the plane's normal is +z, and a turning sphere's surface moves
// along its normal as its centre does); for the vehicle and the load the rate at which their
// centres' distance shrinks. The first state in contact lies less than one step past the moment
// of contact, so the speed is that at the moment of contact to within one step of free
// acceleration, |a| dt.
// Limits: the vehicle on the ground limits.max_touchdown_speed_m_s, a payload link on the ground
// limits.max_load_touchdown_speed_m_s, the vehicle and the load the smaller of the two (each body
// takes no more than its own limit). A speed equal to its limit is not a crash.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/Params.hpp"
#include "engine/RunResult.hpp"
#include "engine/SimSample.hpp"
#include "engine/SimState.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {

/// One impact over its limit.
struct Impact {
  enum class Pair { VehicleGround, LinkGround, VehicleLoad };
  Pair pair = Pair::VehicleGround;
  std::size_t link = 0;  ///< LinkGround: which payload link
  double speed_m_s = 0.0;
  double limit_m_s = 0.0;
  const char* limit_key = "";  ///< the limit's scenario key, for the message
  double t_s = 0.0;
};

/// "crashed at t = 0.78 s: the load touched the ground at 6.5 m/s
/// (limits.max_load_touchdown_speed_m_s = 2 m/s)"; a chain's other links are named as in the
/// telemetry ("chain link 3", counted from 1 at the attachment).
std::string crashMessage(const Impact& impact, PayloadKind kind, std::size_t link_count);

/// Judges every contact onset of a run against the limits (the rule above).
class ImpactCheck {
 public:
  ImpactCheck(const DivergenceLimits& limits, const VehicleParams& vehicle,
              const PayloadParams& payload, bool ground_enabled);

  /// The pairs touching in a state before any step: the vehicle and the load if they overlap.
  ContactFlags initialContacts(const BodyKinematics& k) const;
  /// Before a step: the closing speeds of the state about to be stepped, and whether the
  /// vehicle and the load overlap in it (scratch, not state).
  void beforeStep(const BodyKinematics& k);
  /// After it: the ground's contacts of that step (VehicleModel::groundContact) and the
  /// vehicle-load overlap of the state it started from; every onset counted in `result`
  /// (touchdowns, the fastest); `flags` becomes these contacts. True, with `impact` filled, when
  /// an onset was faster than its limit (the first one in the order vehicle-ground, links top to
  /// bottom, vehicle-load).
  /// Whether any impact can happen at all (a ground, or a load that can reach the vehicle);
  /// when not, the loop skips beforeStep and afterStep (nothing to judge).
  bool active() const { return ground_ || vehicle_load_possible_; }
  bool afterStep(const GroundContact& ground, double t_s, ContactFlags& flags, RunResult& result,
                 Impact& impact) const;

 private:
  bool vehicleLoadTouching(const BodyKinematics& k) const;
  DivergenceLimits limits_;
  double contact_distance_m_;  ///< vehicle sphere + load sphere
  bool ground_;
  bool vehicle_load_possible_;       ///< false: a rod too long for its mass to reach the vehicle
  double vehicle_ground_m_s_ = 0.0;  ///< closing speeds before the step
  std::vector<double> link_ground_m_s_;  ///< per link
  double vehicle_load_m_s_ = 0.0;
  bool vehicle_load_touching_ = false;  ///< in the state before the step
};

}  // namespace slungsim
