#include "engine/Impacts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slungsim {
namespace {

/// Counts an onset at `speed_m_s`: how many, and the fastest (NaN until the first).
void countOnset(double speed_m_s, std::int64_t& count, double& fastest_m_s) {
  ++count;
  if (!(speed_m_s <= fastest_m_s)) fastest_m_s = speed_m_s;
}

}  // namespace

std::string crashMessage(const Impact& impact, PayloadKind kind, std::size_t link_count) {
  std::ostringstream msg;
  msg << "crashed at t = " << impact.t_s << " s: ";
  const bool load = kind != PayloadKind::Chain || impact.link + 1 == link_count;
  switch (impact.pair) {
    case Impact::Pair::VehicleGround:
      msg << "the vehicle touched down at ";
      break;
    case Impact::Pair::LinkGround:
      if (load) {
        msg << "the load touched the ground at ";
      } else {
        msg << "chain link " << impact.link + 1 << " touched the ground at ";
      }
      break;
    case Impact::Pair::VehicleLoad:
      msg << "the vehicle and the load touched at ";
      break;
  }
  msg << impact.speed_m_s << " m/s (" << impact.limit_key << " = " << impact.limit_m_s << " m/s)";
  return msg.str();
}

ImpactCheck::ImpactCheck(const DivergenceLimits& limits, const VehicleParams& vehicle,
                         const PayloadParams& payload, bool ground_enabled)
    : limits_(limits),
      contact_distance_m_(vehicle.collision_radius_m + payloadCollisionRadius_m(payload)),
      ground_(ground_enabled),
      // A rigid rod keeps its mass at least |l - h| from the vehicle's centre (the hinge h below
      // it, the mass l beyond the hinge): farther than contact, the two can never touch.
      vehicle_load_possible_(payload.kind != PayloadKind::Rod ||
                             std::abs(payload.rod_length_m - payload.hinge_offset_m) <=
                                 contact_distance_m_) {}

bool ImpactCheck::vehicleLoadTouching(const BodyKinematics& k) const {
  return vehicle_load_possible_ &&
         (k.p_mass_W - k.vehicles.front().p_W).norm() <= contact_distance_m_;
}

ContactFlags ImpactCheck::initialContacts(const BodyKinematics& k) const {
  ContactFlags f;
  f.link_ground.assign(k.links.size(), 0);
  f.vehicle_load = vehicleLoadTouching(k);
  return f;
}

void ImpactCheck::beforeStep(const BodyKinematics& k) {
  const Eigen::Vector3d d = k.p_mass_W - k.vehicles.front().p_W;
  const double distance = d.norm();
  // The distance shrinks at -(d . v_rel) / |d| (0 for coincident centres: no direction).
  vehicle_load_m_s_ = distance > 0 ? -d.dot(k.v_mass_W - k.vehicles.front().v_W) / distance : 0.0;
  vehicle_load_touching_ = vehicleLoadTouching(k);
  if (!ground_) return;
  vehicle_ground_m_s_ = -k.vehicles.front().v_W.z();
  link_ground_m_s_.resize(k.links.size());
  for (std::size_t i = 0; i < k.links.size(); ++i) link_ground_m_s_[i] = -k.links[i].v_end_W.z();
}

bool ImpactCheck::afterStep(const GroundContact& ground, double t_s, ContactFlags& flags,
                            RunResult& result, Impact& impact) const {
  bool crashed = false;
  auto judge = [&](Impact::Pair pair, std::size_t link, double speed_m_s, double limit_m_s,
                   const char* key) {
    if (crashed || speed_m_s <= limit_m_s) return;
    crashed = true;
    impact = Impact{pair, link, speed_m_s, limit_m_s, key, t_s};
  };
  if (ground_) {
    // A touchdown's speed toward the ground (>= 0: a body lifting off as the ground first
    // pushes it was not coming down).
    if (ground.vehicle_touching && !flags.vehicle_ground) {
      const double speed = std::max(0.0, vehicle_ground_m_s_);
      if (result.touchdown_count == 0) result.first_touchdown_time_s = t_s;
      countOnset(speed, result.touchdown_count, result.max_touchdown_speed_m_s);
      judge(Impact::Pair::VehicleGround, 0, speed, limits_.max_touchdown_speed_m_s,
            "limits.max_touchdown_speed_m_s");
    }
    flags.vehicle_ground = ground.vehicle_touching;
    flags.link_ground.resize(ground.link_impulse_Ns.size(), 0);
    for (std::size_t i = 0; i < ground.link_impulse_Ns.size(); ++i) {
      const bool touching = ground.linkTouching(i);
      if (touching && !flags.link_ground[i]) {
        const double speed = std::max(0.0, link_ground_m_s_[i]);
        countOnset(speed, result.load_touchdown_count, result.max_load_touchdown_speed_m_s);
        judge(Impact::Pair::LinkGround, i, speed, limits_.max_load_touchdown_speed_m_s,
              "limits.max_load_touchdown_speed_m_s");
      }
      flags.link_ground[i] = touching;
    }
  }
  if (vehicle_load_touching_ && !flags.vehicle_load) {
    const double speed = std::max(0.0, vehicle_load_m_s_);
    countOnset(speed, result.vehicle_load_contact_count, result.max_vehicle_load_speed_m_s);
    const bool vehicle_stricter =
        limits_.max_touchdown_speed_m_s <= limits_.max_load_touchdown_speed_m_s;
    judge(Impact::Pair::VehicleLoad, 0, speed,
          vehicle_stricter ? limits_.max_touchdown_speed_m_s : limits_.max_load_touchdown_speed_m_s,
          vehicle_stricter ? "limits.max_touchdown_speed_m_s"
                           : "limits.max_load_touchdown_speed_m_s");
  }
  flags.vehicle_load = vehicle_load_touching_;
  return crashed;
}

}  // namespace slungsim
