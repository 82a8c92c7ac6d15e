// What a Simulation reports of its state: the observation a controller gets, the sample the
// observers get, and the copyable SimState with its exact restore (docs/ARCHITECTURE.md, "State").
#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/Attitude.hpp"
#include "engine/Simulation.hpp"

namespace slungsim {

Observation Simulation::trueObservation(std::size_t vehicle) const {
  if (vehicle >= vehicles_.size()) throw std::out_of_range("no vehicle " + std::to_string(vehicle));
  Observation o;
  fillTrueObservation(vehicle, o);
  return o;
}

void Simulation::trueObservation(std::size_t vehicle, Observation& into) const {
  if (vehicle >= vehicles_.size()) throw std::out_of_range("no vehicle " + std::to_string(vehicle));
  fillTrueObservation(vehicle, into);
}

// Every field assigned (whatever `o` held before), the payload's vectors resized in place: the
// loop refills one Observation every control tick without allocating.
void Simulation::fillTrueObservation(std::size_t vehicle, Observation& o) const {
  o.t_s = time_s();
  const BodyKinematics& k = model_->kinematics();
  const VehicleKinematics& v = k.vehicles[vehicle];
  o.p_W = v.p_W;
  o.v_W = v.v_W;
  o.q_WB = model_->attitude_WB();
  o.w_B = v.w_B;
  model_->rodAngles(o.alpha_rad, o.alpha_rate_rad_s, o.beta_rad, o.beta_rate_rad_s);
  PayloadObservation& payload = o.payload;
  payload.link_dir_W.resize(k.links.size());
  payload.link_dir_rate_W.resize(k.links.size());
  for (std::size_t i = 0; i < k.links.size(); ++i) {
    payload.link_dir_W[i] = k.links[i].dir_W;
    payload.link_dir_rate_W[i] = k.links[i].w_W.cross(k.links[i].dir_W);
  }
  payload.attachment_dir_W = payload.link_dir_W.front();
  payload.attachment_dir_rate_W = payload.link_dir_rate_W.front();
  payload.load_p_W = k.p_mass_W;
  payload.load_v_W = k.v_mass_W;
  payload.line_tension_N = model_->lineTension_N();
  payload.line_taut = model_->lineTaut();
}

SimSample Simulation::sample() const {
  SimSample s;
  fillSample(s);
  return s;
}

// Every field assigned; the vectors keep their storage (the observers' sample is refilled every
// logged tick without allocating).
void Simulation::fillSample(SimSample& s) const {
  s.tick = tick_;
  s.t_s = time_s();
  s.body = model_->kinematics();
  s.vehicles.resize(vehicles_.size());
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    const VehicleRuntime& v = vehicles_[i];
    VehicleSample& out = s.vehicles[i];
    out.q_WB = model_->attitude_WB();
    const EulerZYX e = eulerZYX(out.q_WB);
    out.roll_rad = e.roll_rad;
    out.pitch_rad = e.pitch_rad;
    out.yaw_rad = e.yaw_rad;
    model_->rodAngles(out.alpha_rad, out.alpha_rate_rad_s, out.beta_rad, out.beta_rate_rad_s);
    out.hinge_alpha_rad = model_->hinges().alpha_q_rad;
    out.line_tension_N = model_->lineTension_N();
    out.command = v.actuators.held_command;
    out.rotor_command_N = v.actuators.rotor_command_N;
    // Delivered: the motor state times the share its rotor's fault in effect at t leaves, the
    // share applied over [t, t + dt) (the speed is that of the delivered force: a failed rotor
    // is shown stopped).
    out.rotor_thrust_N = deliveredRotorForces_N(v.actuators.rotor_force_N, v.faults, s.t_s);
    const double kf = setup_.vehicles[i].params.rotors.thrust_coefficient_N_s2;
    for (int r = 0; r < kRotorCount; ++r) {
      const double f = std::max(0.0, out.rotor_thrust_N[r]);
      out.rotor_speed_rad_s[r] = v.mixer.rotors()[r].spin * (kf > 0 ? std::sqrt(f / kf) : 0);
    }
    out.reference = reference_->at(s.t_s);  // the reference at this sample's time, not the held
  }
  s.aero = accumulator_.aero;
}

SimState Simulation::state() const {
  SimState s;
  s.tick = tick_;
  s.bodies = model_->state();
  s.vehicles.reserve(vehicles_.size());
  for (const VehicleRuntime& v : vehicles_) {
    s.vehicles.push_back(
        {v.actuators, v.input_noise_rng, v.jitter_rng, v.sensors.state(), v.controller->clone()});
  }
  if (aero_.turbulence) s.turbulence = aero_.turbulence->state();
  s.aero = accumulator_.aero;
  s.progress = result_;
  s.finished = finished_;
  s.contacts = contacts_;
  s.line_taut = line_taut_;
  return s;
}

void Simulation::setState(const SimState& s) {
  if (s.tick < 0 || s.tick > total_ticks_) {
    throw std::invalid_argument("state tick " + std::to_string(s.tick) +
                                " is outside this run (0.." + std::to_string(total_ticks_) + ")");
  }
  if (s.turbulence.has_value() != (aero_.turbulence != nullptr)) {
    throw std::invalid_argument(
        "state and simulation disagree on turbulence: the state comes from another setup");
  }
  if (s.vehicles.size() != vehicles_.size() ||
      s.aero.vehicles.size() != accumulator_.aero.vehicles.size()) {
    throw std::invalid_argument("the state has " + std::to_string(s.vehicles.size()) +
                                " vehicles, this simulation " + std::to_string(vehicles_.size()) +
                                ": the state comes from another setup");
  }
  model_->setState(s.bodies);
  tick_ = s.tick;
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    VehicleRuntime& v = vehicles_[i];
    const VehicleState& from = s.vehicles[i];
    v.actuators = from.actuators;
    v.input_noise_rng = from.input_noise_rng;
    v.jitter_rng = from.jitter_rng;
    v.sensors.setState(from.sensors);
    if (from.controller) v.controller = from.controller->clone();
  }
  if (aero_.turbulence) aero_.turbulence->setState(*s.turbulence);
  accumulator_.clear();
  accumulator_.aero = s.aero;
  result_ = s.progress;
  finished_ = s.finished;
  contacts_ = s.contacts;
  line_taut_ = s.line_taut;
}

}  // namespace slungsim
