#include "engine/TeamSimulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/RodAngles.hpp"
#include "engine/RotorFaults.hpp"
#include "engine/RunLoop.hpp"

namespace slungsim {

namespace {

double tiltOf(const Eigen::Matrix3d& R_WB) {
  return std::acos(std::clamp(R_WB(2, 2), -1.0, 1.0));
}

/// The angle from down-vertical of the line from the vehicles' centroid to the payload's CoM.
double hangAngle_rad(const TeamKinematics& k) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  const double n = static_cast<double>(k.vehicles.size());
  for (const TeamKinematics::Body& v : k.vehicles) centroid += v.p_W / n;
  const Eigen::Vector3d hang = k.payload.p_W - centroid;
  return std::atan2(hang.head<2>().norm(), -hang.z());
}

}  // namespace

TeamSimulation::TeamSimulation(const TeamSetup& setup, std::unique_ptr<TeamController> controller,
                               std::shared_ptr<const ReferenceTrajectory> payload_reference)
    : setup_(setup),
      dt_s_(1.0 / setup.sim.rates.physics_rate_hz),
      controller_(std::move(controller)),
      reference_(std::move(payload_reference)) {
  const RateParams& r = setup.sim.rates;
  if (!(r.physics_rate_hz > 0) || !std::isfinite(r.physics_rate_hz) || r.control_period_ticks < 1 ||
      r.log_period_ticks < 1) {
    throw std::invalid_argument("team: physics_rate_hz must be > 0, the periods >= 1 tick");
  }
  if (!controller_) throw std::invalid_argument("team: a team controller is required");
  if (!reference_) throw std::invalid_argument("team: a payload reference is required");
  for (std::size_t i = 0; i < setup.bodies.lines.size(); ++i) {
    if (setup.bodies.lines[i].vehicle != i) {
      throw std::invalid_argument("team: line " + std::to_string(i) + " must hang from vehicle " +
                                  std::to_string(i));
    }
  }
  const double ticks = setup.sim.duration_s * r.physics_rate_hz;
  if (!(setup.sim.duration_s > 0) || !(ticks <= 9007199254740992.0)) {
    throw std::invalid_argument("team: duration_s must be > 0 and at most 2^53 ticks");
  }
  total_ticks_ = std::llround(ticks);
  model_ = std::make_unique<TeamModel>(setup.bodies, setup.sim.gravity_m_s2, dt_s_);
  model_->setInitialState(setup.initial);
  plant_ = teamPlantModel(setup);
  checkTeamPlant(plant_);
  const std::size_t n = setup.bodies.vehicles.size();
  for (const VehicleParams& v : setup.bodies.vehicles) {
    validateRotorFaults(v.faults);
    VehicleRuntime runtime(v.rotors);
    const double tau = v.rotors.motor_time_constant_s;
    if (tau < 0) throw std::invalid_argument("RotorParams::motor_time_constant_s must be >= 0");
    runtime.motor_blend = tau > 0 ? 1.0 - std::exp(-dt_s_ / tau) : 1.0;
    vehicles_.push_back(std::move(runtime));
  }
  observations_.resize(n);
  commands_.resize(n);
  metrics_.lines.resize(n);
  metrics_.vehicles.resize(n);
  taut_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    taut_[i] = model_->lineTaut(i);
    if (taut_[i]) metrics_.lines[i].first_taut_s = 0.0;
  }
  swing_start_rad_ = hangAngle_rad(model_->kinematics());
  controller_->reset();
}

void TeamSimulation::addObserver(int period_ticks, Observer callback) {
  if (period_ticks < 1) throw std::invalid_argument("observer period must be >= 1 tick");
  observers_.emplace_back(period_ticks, std::move(callback));
}

// Vehicle i as a single-vehicle law sees it: its own body, and its own line as its payload (the
// load at the line's lower end, the payload's attachment point).
void TeamSimulation::fillObservations() {
  const TeamKinematics& k = model_->kinematics();
  const double t = time_s();
  const std::vector<double>& tension = model_->lineTensions_N();
  payload_.t_s = t;
  payload_.p_W = k.payload.p_W;
  payload_.v_W = k.payload.v_W;
  payload_.q_WP = Eigen::Quaterniond(k.payload.R_WB);
  payload_.w_P = k.payload.R_WB.transpose() * k.payload.w_W;
  const std::size_t n = k.vehicles.size();
  payload_.line_dir_W.resize(n);
  payload_.line_dir_rate_W.resize(n);
  payload_.line_tension_N.resize(n);
  payload_.line_taut.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const TeamKinematics::Body& v = k.vehicles[i];
    const TeamKinematics::Line& l = k.lines[i];
    Observation& o = observations_[i];
    o.t_s = t;
    o.p_W = v.p_W;
    o.v_W = v.v_W;
    o.q_WB = Eigen::Quaterniond(v.R_WB);
    o.w_B = v.R_WB.transpose() * v.w_W;
    const RodAngles a = rodAnglesOf(l.dir_W, l.dir_rate_W);
    o.alpha_rad = a.alpha_rad;
    o.alpha_rate_rad_s = a.alpha_rate_rad_s;
    o.beta_rad = a.beta_rad;
    o.beta_rate_rad_s = a.beta_rate_rad_s;
    o.payload.link_dir_W.assign(1, l.dir_W);
    o.payload.link_dir_rate_W.assign(1, l.dir_rate_W);
    o.payload.load_p_W = l.p_bottom_W;
    o.payload.load_v_W = l.v_bottom_W;
    o.payload.attachment_dir_W = l.dir_W;
    o.payload.attachment_dir_rate_W = l.dir_rate_W;
    o.payload.line_tension_N = tension[i];
    o.payload.line_taut = model_->lineTaut(i);
    payload_.line_dir_W[i] = l.dir_W;
    payload_.line_dir_rate_W[i] = l.dir_rate_W;
    payload_.line_tension_N[i] = tension[i];
    payload_.line_taut[i] = o.payload.line_taut;
  }
}

bool TeamSimulation::updateController(double t) {
  try {
    fillObservations();
    controller_->update(observations_, payload_, reference_->at(t), commands_);
  } catch (const std::exception& e) {
    notifyObservers(true);
    finish(RunStatus::ControllerError,
           "controller error at t = " + std::to_string(t) + " s: " + e.what());
    return false;
  }
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    const Command& c = commands_[i];
    if (c.fail_safe) {
      if (result_.controller_failsafe_count == 0) result_.first_failsafe_time_s = t;
      ++result_.controller_failsafe_count;
    }
    VehicleRuntime& v = vehicles_[i];
    v.held = c;
    v.rotor_command_N = v.mixer.rotorForces_N(c);
    if (v.first_command) {
      v.rotor_force_N = v.rotor_command_N;  // the rotors start spun up to the first command
      v.first_command = false;
    }
  }
  return true;
}

TeamSample TeamSimulation::sample() const {
  TeamSample s;
  s.t_s = time_s();
  s.tick = tick_;
  s.bodies = model_->kinematics();
  s.line_tension_N = model_->lineTensions_N();
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    s.line_taut.push_back(model_->lineTaut(i));
    s.commands.push_back(vehicles_[i].held);
    s.rotor_thrust_N.push_back(vehicles_[i].rotor_force_N);
  }
  s.payload_reference = reference_->at(s.t_s);
  return s;
}

void TeamSimulation::notifyObservers(bool final_sample) {
  bool any = false;
  for (const auto& [period, callback] : observers_) {
    any = any || final_sample || tick_ % period == 0;
  }
  if (!any) return;
  const TeamSample s = sample();
  for (const auto& [period, callback] : observers_) {
    if (final_sample || tick_ % period == 0) callback(s);
  }
}

bool TeamSimulation::step() {
  if (finished_) return false;
  if (tick_ >= total_ticks_) {
    notifyObservers(true);
    finish(RunStatus::Completed, "");
    return false;
  }
  const double t = time_s();
  if (tick_ % setup_.sim.rates.control_period_ticks == 0 && !updateController(t)) return false;
  notifyObservers(false);
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    VehicleRuntime& v = vehicles_[i];
    for (int r = 0; r < kRotorCount; ++r) {  // motor lag, as Simulation::advanceBodies
      v.rotor_force_N[r] += v.motor_blend * (v.rotor_command_N[r] - v.rotor_force_N[r]);
    }
    const std::vector<RotorFault>& faults = setup_.bodies.vehicles[i].faults;
    model_->applyRotorForces(
        i, faults.empty() ? v.rotor_force_N : deliveredRotorForces_N(v.rotor_force_N, faults, t));
  }
  model_->step();
  ++tick_;
  return !endedByTheStep();
}

// What a tick measured: tracking, tilt and swing, each line's pull and snatches, the vehicles.
void TeamSimulation::track() {
  const TeamKinematics& k = model_->kinematics();
  const double t = time_s();
  const Reference ref = reference_->at(t);
  const double error = (k.payload.p_W - ref.p_W).norm();
  const double tilt = tiltOf(k.payload.R_WB);
  error_sq_sum_ += error * error;
  tilt_sq_sum_ += tilt * tilt;
  ++tracked_;
  metrics_.payload_position_error_max_m = std::max(metrics_.payload_position_error_max_m, error);
  metrics_.payload_position_error_rms_m = std::sqrt(error_sq_sum_ / static_cast<double>(tracked_));
  metrics_.payload_tilt_max_rad = std::max(metrics_.payload_tilt_max_rad, tilt);
  metrics_.payload_tilt_rms_rad = std::sqrt(tilt_sq_sum_ / static_cast<double>(tracked_));
  const double swing = std::abs(hangAngle_rad(k) - swing_start_rad_);
  metrics_.payload_swing_max_rad = std::max(metrics_.payload_swing_max_rad, swing);
  const std::vector<double>& tension = model_->lineTensions_N();
  for (std::size_t i = 0; i < k.lines.size(); ++i) {
    TeamMetrics::Line& line = metrics_.lines[i];
    line.max_tension_N = std::max(line.max_tension_N, tension[i]);
    const bool taut = model_->lineTaut(i);
    if (taut && !taut_[i]) {
      ++line.snatches;
      if (std::isnan(line.first_taut_s)) line.first_taut_s = t;
    }
    taut_[i] = taut;
    TeamMetrics::Vehicle& v = metrics_.vehicles[i];
    v.tilt_max_rad = std::max(v.tilt_max_rad, tiltOf(k.vehicles[i].R_WB));
    v.thrust_max_N = std::max(v.thrust_max_N, vehicles_[i].held.thrust_N);
  }
}

bool TeamSimulation::endedByTheStep() {
  const DivergenceLimits& limits = setup_.sim.limits;
  std::ostringstream why;
  if (!model_->finite()) {
    why << "state became NaN/Inf";
  } else {
    const TeamKinematics& k = model_->kinematics();
    auto check = [&](const TeamKinematics::Body& b, const std::string& name) {
      if (!why.str().empty()) return;
      if (b.p_W.norm() > limits.max_distance_m) {
        why << name << " " << b.p_W.norm()
            << " m from the origin (limits.max_distance_m = " << limits.max_distance_m << ")";
      } else if (b.v_W.norm() > limits.max_speed_m_s) {
        why << name << " speed " << b.v_W.norm()
            << " m/s (limits.max_speed_m_s = " << limits.max_speed_m_s << ")";
      } else if (b.w_W.norm() > limits.max_body_rate_rad_s) {
        why << name
            << " angular rate above limits.max_body_rate_rad_s = " << limits.max_body_rate_rad_s
            << " rad/s";
      }
    };
    check(k.payload, "payload");
    for (std::size_t i = 0; i < k.vehicles.size(); ++i) {
      check(k.vehicles[i], "vehicle " + std::to_string(i));
    }
  }
  if (!why.str().empty()) {
    std::ostringstream msg;
    msg << "diverged at t = " << time_s() << " s: " << why.str();
    notifyObservers(true);
    finish(RunStatus::Diverged, msg.str());
    return true;
  }
  track();
  // A vehicle upside down cannot hold its line: the team has turned over (a crash, not a flight
  // that "completed" with its payload above the vehicles). track() has just measured each tilt;
  // the run ends at the first tick one passes 90 degrees, so its largest is this tick's.
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    const double tilt = metrics_.vehicles[i].tilt_max_rad;
    if (tilt > M_PI / 2) {
      std::ostringstream msg;
      msg << "crashed at t = " << time_s() << " s: vehicle " << i << " turned over (tilt "
          << tilt * 180 / M_PI << " deg)";
      notifyObservers(true);
      finish(RunStatus::Crashed, msg.str());
      return true;
    }
  }
  const TeamClearance clearance =
      teamClearance(model_->kinematics(), setup_.bodies, setup_.line_radius_m);
  metrics_.min_vehicle_gap_m = std::min(metrics_.min_vehicle_gap_m, clearance.min_vehicle_gap_m);
  if (clearance.contact) {
    std::ostringstream msg;
    msg << "crashed at t = " << time_s() << " s: " << clearance.contact->describe();
    notifyObservers(true);
    finish(RunStatus::Crashed, msg.str());
    return true;
  }
  return false;
}

void TeamSimulation::finish(RunStatus status, std::string message) {
  // a run a rotor fault may have ended says which faults were in effect over its last step
  if (status == RunStatus::Crashed || status == RunStatus::Diverged) {
    const double last_step_s = static_cast<double>(std::max<std::int64_t>(tick_ - 1, 0)) * dt_s_;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const std::string faults =
          rotorFaultsInEffectText(setup_.bodies.vehicles[i].faults, last_step_s);
      if (!faults.empty()) message += " (vehicle " + std::to_string(i) + ": " + faults + ")";
    }
  }
  result_.status = status;
  result_.message = std::move(message);
  finished_ = true;
}

void TeamSimulation::interrupt() {
  if (finished_) return;
  notifyObservers(true);
  finish(RunStatus::Interrupted, "interrupted at t = " + std::to_string(time_s()) + " s");
}

RunResult TeamSimulation::result() const {
  RunResult r = result_;
  r.t_end_s = time_s();
  r.ticks = tick_;
  return r;
}

RunResult TeamSimulation::run(const std::atomic<bool>* stop_requested) {
  result_.wall_time_s = stepUntilDone_s(*this, stop_requested);
  return result();
}

}  // namespace slungsim
