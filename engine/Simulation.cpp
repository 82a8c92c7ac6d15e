#include "engine/Simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "controllers/Attitude.hpp"
#include "engine/AeroFields.hpp"
#include "engine/RandomStreams.hpp"
#include "engine/RunLoop.hpp"
#include "engine/SlungPayload.hpp"

namespace slungsim {
namespace {

constexpr double kMaxTicks = 9007199254740992.0;  // 2^53: every tick count exact in a double

void validateRates(const RateParams& r) {
  if (!(r.physics_rate_hz > 0) || !std::isfinite(r.physics_rate_hz)) {
    throw std::invalid_argument("RateParams::physics_rate_hz must be finite and > 0");
  }
  if (r.control_period_ticks < 1) {
    throw std::invalid_argument("RateParams::control_period_ticks must be >= 1");
  }
  if (r.log_period_ticks < 1) {
    throw std::invalid_argument("RateParams::log_period_ticks must be >= 1");
  }
}

/// The stream of vehicle `index` for `consumer`: the run's own name for vehicle 0 (so a
/// one-vehicle run draws what it always drew), suffixed "/vehicle<i>" for the others.
std::mt19937_64 vehicleStream(std::uint64_t seed, std::size_t index, const std::string& consumer) {
  const RandomStreams streams(seed);
  return streams.stream(index == 0 ? consumer : consumer + "/vehicle" + std::to_string(index));
}

const VehicleSetup& onlyVehicle(const SimulationSetup& setup) {
  if (setup.vehicles.size() != 1) {
    throw std::invalid_argument("the engine builds exactly one vehicle and its payload; got " +
                                std::to_string(setup.vehicles.size()) + " vehicles");
  }
  return setup.vehicles.front();
}

}  // namespace

PlantModel plantModelFor(const SimulationSetup& s, std::size_t vehicle) {
  const VehicleParams& v = s.vehicles.at(vehicle).params;
  const Mixer mixer(v.rotors);
  PlantModel p;
  p.vehicle_mass_kg = v.mass_kg;
  p.payload_mass_kg = payloadMass_kg(s.payload);
  p.rod_length_m = payloadLength_m(s.payload);
  p.inertia_B_kgm2 = v.inertia_B_kgm2;
  p.gravity_m_s2 = s.sim.gravity_m_s2;
  p.arm_length_m = v.rotors.arm_length_m;
  p.max_rotor_thrust_N = v.rotors.max_thrust_N;
  p.max_thrust_N = mixer.maxThrust_N();
  p.torque_arm_B_m = mixer.torqueArm_B_m();
  p.max_torque_B_Nm = mixer.maxTorque_B_Nm();
  p.control_period_s = s.sim.rates.control_period_ticks / s.sim.rates.physics_rate_hz;
  return p;
}

Simulation::VehicleRuntime::VehicleRuntime(const VehicleSetup& setup, const SimulationSetup& run,
                                           std::size_t index, std::unique_ptr<Controller> law)
    : controller(std::move(law)),
      mixer(setup.params.rotors),
      sensors(run.sensors, vehicleStream(run.sim.seed, index, "sensor_noise")),
      input_noise_rng(vehicleStream(run.sim.seed, index, "input_noise")),
      jitter_rng(vehicleStream(run.sim.seed, index, "timing_jitter")) {
  if (!controller) throw std::invalid_argument("a controller is required");
  const double tau = setup.params.rotors.motor_time_constant_s;
  if (tau < 0) throw std::invalid_argument("RotorParams::motor_time_constant_s must be >= 0");
  const double dt_s = 1.0 / run.sim.rates.physics_rate_hz;
  motor_blend = tau > 0 ? 1.0 - std::exp(-dt_s / tau) : 1.0;
  validateRotorFaults(setup.params.faults);
  faults = setup.params.faults;
}

namespace {
std::vector<std::unique_ptr<Controller>> oneController(std::unique_ptr<Controller> controller) {
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::move(controller));
  return controllers;
}
}  // namespace

Simulation::Simulation(const SimulationSetup& setup, std::unique_ptr<Controller> controller,
                       std::shared_ptr<const ReferenceTrajectory> reference)
    : Simulation(setup, oneController(std::move(controller)), std::move(reference)) {}

Simulation::Simulation(const SimulationSetup& setup,
                       std::vector<std::unique_ptr<Controller>> controllers,
                       std::shared_ptr<const ReferenceTrajectory> reference)
    : setup_(setup),
      dt_s_(1.0 / setup.sim.rates.physics_rate_hz),
      total_ticks_(0),
      reference_(std::move(reference)),
      impacts_(setup.sim.limits, onlyVehicle(setup).params, setup.payload,
               setup.sim.ground.enabled) {
  if (controllers.size() != setup.vehicles.size()) {
    throw std::invalid_argument(
        "one controller per vehicle: " + std::to_string(controllers.size()) + " for " +
        std::to_string(setup.vehicles.size()) + " vehicles");
  }
  validateRates(setup.sim.rates);
  setup.sensors.validate(setup.sim.rates.control_period_ticks);
  vehicles_.reserve(setup.vehicles.size());
  for (std::size_t i = 0; i < setup.vehicles.size(); ++i) {
    vehicles_.emplace_back(setup.vehicles[i], setup, i, std::move(controllers[i]));
  }
  if (!reference_) throw std::invalid_argument("a reference trajectory is required");
  validateSetup();
  total_ticks_ = std::llround(setup.sim.duration_s * setup.sim.rates.physics_rate_hz);
  const VehicleSetup& vehicle = setup.vehicles.front();
  model_ = std::make_unique<VehicleModel>(vehicle.params, setup.payload, setup.sim.gravity_m_s2,
                                          dt_s_, setup.sim.ground);
  model_->setInitialState(vehicle.initial);
  line_taut_ = model_->lineTaut();
  contacts_ = impacts_.initialContacts(model_->kinematics());
  accumulator_.aero.vehicles.resize(setup.vehicles.size());
  sample_.vehicles.resize(setup.vehicles.size());
  if (setup.aero.enabled()) aero_ = makeAeroFields(setup.aero, RandomStreams(setup.sim.seed));
  for (VehicleRuntime& v : vehicles_) v.controller->reset();
}

// The streams exactly as the constructor seeds them (VehicleRuntime, makeAeroFields).
void Simulation::seedInitialState(std::uint64_t seed, SimState& state) const {
  if (state.vehicles.size() != vehicles_.size() ||
      state.turbulence.has_value() != (aero_.turbulence != nullptr)) {
    throw std::invalid_argument("seedInitialState: the state comes from another setup");
  }
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    VehicleState& v = state.vehicles[i];
    v.input_noise_rng = vehicleStream(seed, i, "input_noise");
    v.jitter_rng = vehicleStream(seed, i, "timing_jitter");
    v.sensors.rng = vehicleStream(seed, i, "sensor_noise");
  }
  if (state.turbulence) {
    *state.turbulence = makeAeroFields(setup_.aero, RandomStreams(seed)).turbulence->state();
  }
}

void Simulation::validateSetup() const {
  const SimulationSetup& setup = setup_;
  // The tick count must be an exact integer (llround of anything larger is unspecified).
  const double ticks = setup.sim.duration_s * setup.sim.rates.physics_rate_hz;
  if (!(setup.sim.duration_s > 0) || !(ticks <= kMaxTicks)) {
    std::ostringstream msg;
    msg << "SimulationParams::duration_s must be > 0 and at most 2^53 physics ticks, got "
        << setup.sim.duration_s << " s at a physics rate of " << setup.sim.rates.physics_rate_hz
        << " Hz (" << ticks << " ticks)";
    throw std::invalid_argument(msg.str());
  }
  if (!(setup.sim.limits.max_touchdown_speed_m_s >= 0)) {
    throw std::invalid_argument("DivergenceLimits::max_touchdown_speed_m_s must be >= 0");
  }
  if (!(setup.sim.limits.max_load_touchdown_speed_m_s >= 0)) {
    throw std::invalid_argument("DivergenceLimits::max_load_touchdown_speed_m_s must be >= 0");
  }
  if (setup.sim.input_noise.thrust_variance_N2 < 0 ||
      setup.sim.input_noise.torque_variance_Nm2 < 0) {
    throw std::invalid_argument("InputNoiseParams: the variances must be >= 0");
  }
}

Simulation::~Simulation() = default;

PlantModel Simulation::plantModel(std::size_t vehicle) const {
  return plantModelFor(setup_, vehicle);
}

void Simulation::addForceField(std::unique_ptr<ForceField> field) {
  fields_.push_back(std::move(field));
}

void Simulation::addObserver(int period_ticks, Observer callback) {
  if (period_ticks < 1) throw std::invalid_argument("observer period must be >= 1 tick");
  observers_.push_back({period_ticks, std::move(callback)});
}

void Simulation::controlUpdate(std::size_t vehicle) {
  VehicleRuntime& v = vehicles_[vehicle];
  const double t = time_s();
  const Reference reference = reference_->at(t);
  fillTrueObservation(vehicle, v.truth);
  Command c = v.controller->update(v.sensors.measure(v.truth), reference);
  if (c.fail_safe) {
    if (result_.controller_failsafe_count == 0) result_.first_failsafe_time_s = t;
    ++result_.controller_failsafe_count;
  }
  const InputNoiseParams& noise = setup_.sim.input_noise;
  if (noise.thrust_variance_N2 > 0 || noise.torque_variance_Nm2 > 0) {
    std::normal_distribution<double> unit(0.0, 1.0);
    c.thrust_N += std::sqrt(noise.thrust_variance_N2) * unit(v.input_noise_rng);
    for (int i = 0; i < 3; ++i) {
      c.torque_B_Nm[i] += std::sqrt(noise.torque_variance_Nm2) * unit(v.input_noise_rng);
    }
  }
  ActuatorState& act = v.actuators;
  const int jitter = setup_.sensors.jitter_max_ticks;
  if (jitter > 0 && !act.first_command) {
    act.pending_command = c;
    act.pending_apply_tick = tick_ + std::uniform_int_distribution<int>(0, jitter)(v.jitter_rng);
    act.command_pending = true;
  } else {
    applyCommand(v, c);
  }
}

void Simulation::applyCommand(VehicleRuntime& v, const Command& c) {
  ActuatorState& act = v.actuators;
  act.held_command = c;
  act.rotor_command_N = v.mixer.rotorForces_N(c);
  if (act.first_command) {
    act.rotor_force_N = act.rotor_command_N;  // rotors start spun up to the first command
    act.first_command = false;
  }
}

void Simulation::notifyObservers(bool final_sample) {
  bool any = false;
  for (const ObserverEntry& o : observers_) {
    if (final_sample || tick_ % o.period_ticks == 0) any = true;
  }
  if (!any) return;
  fillSample(sample_);
  for (const ObserverEntry& o : observers_) {
    if (final_sample || tick_ % o.period_ticks == 0) o.callback(sample_);
  }
}

bool Simulation::step() {
  if (finished_) return false;
  if (tick_ >= total_ticks_) {
    notifyObservers(true);
    result_.status = RunStatus::Completed;
    finished_ = true;
    return false;
  }
  const double t = time_s();
  if (tick_ % setup_.sim.rates.control_period_ticks == 0 && !updateControllers(t)) return false;
  applyDueCommands();
  accumulateFields(t);
  notifyObservers(false);
  advanceBodies();
  return !endedByTheStep();
}

bool Simulation::updateControllers(double t) {
  try {
    for (std::size_t i = 0; i < vehicles_.size(); ++i) controlUpdate(i);
    return true;
  } catch (const std::exception& e) {
    // A failing control law is a result, not a crash: the run ends here, its telemetry kept.
    notifyObservers(true);
    finish(RunStatus::ControllerError,
           "controller error at t = " + std::to_string(t) + " s: " + e.what());
    return false;
  }
}

void Simulation::applyDueCommands() {
  for (VehicleRuntime& v : vehicles_) {
    if (v.actuators.command_pending && tick_ >= v.actuators.pending_apply_tick) {
      applyCommand(v, v.actuators.pending_command);
      v.actuators.command_pending = false;
    }
  }
}

void Simulation::accumulateFields(double t) {
  aero_.advanceTo(t);
  accumulator_.clear();
  if (!aero_.fields.empty() || !fields_.empty()) {
    const BodyKinematics& k = model_->kinematics();
    aero_.accumulate(t, k, accumulator_);
    for (const auto& field : fields_) field->accumulate(t, k, accumulator_);
  }
}

void Simulation::applyRotors(VehicleRuntime& v, double t_s) {
  // Motor lag: exact discretisation of tau f' = f_cmd - f over one tick (motor_blend).
  ActuatorState& act = v.actuators;
  for (int r = 0; r < kRotorCount; ++r) {
    act.rotor_force_N[r] += v.motor_blend * (act.rotor_command_N[r] - act.rotor_force_N[r]);
  }
  // The motor state stays the unfaulted motor's; a fault scales what its rotor delivers.
  if (v.faults.empty()) {
    model_->applyRotorForces(act.rotor_force_N);
  } else {
    model_->applyRotorForces(deliveredRotorForces_N(act.rotor_force_N, v.faults, t_s));
  }
}

void Simulation::advanceBodies() {
  const double t = time_s();
  for (VehicleRuntime& v : vehicles_) applyRotors(v, t);
  model_->applyPointForces(accumulator_.forces);
  // The closing speeds, before any solver acts (only where an impact can happen: the kinematics
  // are then computed before the step as well as after it).
  if (impacts_.active()) impacts_.beforeStep(model_->kinematics());
  model_->step();
  ++tick_;
}

bool Simulation::endedByTheStep() {
  std::string why;
  if (checkDivergence(why)) {
    std::ostringstream msg;
    msg << "diverged at t = " << time_s() << " s: " << why;
    finish(RunStatus::Diverged, msg.str());
    return true;
  }
  if (setup_.payload.kind == PayloadKind::Cable) trackLine();
  if (checkImpacts()) return true;
  return setup_.payload.kind == PayloadKind::Rod && setup_.payload.alpha_limit_enabled &&
         setup_.payload.alpha_limit_fatal && checkRodLimit();
}

void Simulation::finish(RunStatus status, std::string message) {
  if (status == RunStatus::Diverged || status == RunStatus::Crashed ||
      status == RunStatus::RodLimitHit) {
    // A run a rotor fault may have ended says which faults were in effect over its last step
    // (these statuses are set after a step: it began at tick_ - 1).
    const double last_step_s = static_cast<double>(tick_ - 1) * dt_s_;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const std::string faults = rotorFaultsInEffectText(vehicles_[i].faults, last_step_s);
      if (faults.empty()) continue;
      message += vehicles_.size() == 1 ? " (rotor faults in effect: " + faults + ")"
                                       : " (vehicle " + std::to_string(i) +
                                             " rotor faults in effect: " + faults + ")";
    }
  }
  result_.status = status;
  result_.message = std::move(message);
  finished_ = true;
}

void Simulation::interrupt() {
  if (finished_) return;
  notifyObservers(true);
  finish(RunStatus::Interrupted, "interrupted at t = " + std::to_string(time_s()) + " s");
}

RunResult Simulation::result() const {
  RunResult r = result_;
  r.t_end_s = time_s();
  r.ticks = tick_;
  return r;
}

RunResult Simulation::run(const std::atomic<bool>* stop_requested) {
  result_.wall_time_s = stepUntilDone_s(*this, stop_requested);
  return result();
}

std::unique_ptr<Simulation> makeSimulation(const SimulationSetup& setup,
                                           std::unique_ptr<Controller> controller,
                                           std::shared_ptr<const ReferenceTrajectory> reference) {
  return std::make_unique<Simulation>(setup, std::move(controller), std::move(reference));
}

}  // namespace slungsim
