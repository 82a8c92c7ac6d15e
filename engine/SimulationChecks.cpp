// The checks after each physics step that can end a run: divergence, the cable's snatches (which
// only count), impacts (engine/Impacts.hpp) and the rod's fatal stop.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "engine/Simulation.hpp"

namespace slungsim {
namespace {

/// The largest angular rate of a payload link [rad/s] (their turning, not spin about their axis).
double fastestLink_rad_s(const BodyKinematics& k) {
  double fastest = 0.0;
  for (const LinkKinematics& l : k.links) {
    fastest = std::max(fastest, l.w_W.cross(l.dir_W).norm());
  }
  return fastest;
}

}  // namespace

bool Simulation::checkDivergence(std::string& why) const {
  // From the coordinates (every tick): the kinematics only for the link rates of a chain or
  // cable, and for the message.
  const VehicleModel::BaseMotion vehicle = model_->baseMotion();
  const DivergenceLimits& limits = setup_.sim.limits;
  const bool not_finite = !vehicle.finite;
  const bool too_far = !not_finite && vehicle.p_W.norm() > limits.max_distance_m;
  const bool too_fast = !not_finite && !too_far && vehicle.v_W.norm() > limits.max_speed_m_s;
  const bool turning_too_fast =
      !not_finite && !too_far && !too_fast &&
      (vehicle.w_W.norm() > limits.max_body_rate_rad_s ||
       (setup_.payload.kind == PayloadKind::Rod
            ? std::abs(model_->hinges().alpha_qd_rad_s) > limits.max_body_rate_rad_s
            : fastestLink_rad_s(model_->kinematics()) > limits.max_body_rate_rad_s));
  if (!not_finite && !too_far && !too_fast && !turning_too_fast) return false;
  // The message stream only on the way out: constructing one every tick (its locale) cost 2 % of
  // a 10-link chain's whole loop.
  std::ostringstream msg;
  if (not_finite) {
    msg << "state became NaN/Inf";
  } else if (too_far) {
    msg << "vehicle " << vehicle.p_W.norm()
        << " m from the origin (limits.max_distance_m = " << limits.max_distance_m << ")";
  } else if (too_fast) {
    msg << "vehicle speed " << vehicle.v_W.norm()
        << " m/s (limits.max_speed_m_s = " << limits.max_speed_m_s << ")";
  } else {
    msg << "angular rate above limits.max_body_rate_rad_s = " << limits.max_body_rate_rad_s
        << " rad/s";
  }
  why = msg.str();
  return true;
}

bool Simulation::checkRodLimit() {
  const HingeState h = model_->hinges();
  const double margin = 1e-3;
  const bool at_stop = std::abs(h.alpha_q_rad) >= setup_.payload.alpha_limit_rad - margin ||
                       std::abs(h.beta_q_rad) >= setup_.payload.alpha_limit_rad - margin;
  if (!at_stop) return false;
  notifyObservers(true);
  std::ostringstream msg;
  msg << "rod reached its mechanical stop (" << setup_.payload.alpha_limit_rad
      << " rad) at t = " << time_s() << " s";
  finish(RunStatus::RodLimitHit, msg.str());
  return true;
}

void Simulation::trackLine() {
  const double tension = model_->lineTension_N();
  const bool taut = model_->lineTaut();
  if (tension > result_.max_line_tension_N) {
    result_.max_line_tension_N = tension;
    result_.max_line_tension_time_s = time_s();
  }
  if (taut && std::isnan(result_.first_taut_time_s)) result_.first_taut_time_s = time_s();
  if (taut && !line_taut_) ++result_.line_snatch_count;
  line_taut_ = taut;
}

bool Simulation::checkImpacts() {
  if (!impacts_.active()) return false;
  model_->groundContact(ground_seen_);
  Impact impact;
  if (!impacts_.afterStep(ground_seen_, time_s(), contacts_, result_, impact)) {
    return false;
  }
  notifyObservers(true);
  finish(RunStatus::Crashed,
         crashMessage(impact, setup_.payload.kind, model_->kinematics().links.size()));
  return true;
}

}  // namespace slungsim
