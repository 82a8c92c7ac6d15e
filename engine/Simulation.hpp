#pragma once
// The one fixed-step loop (docs/ARCHITECTURE.md, "The loop"). Tick k, at t_k = k dt:
//   1. every control_period_ticks: Observation -> Controller::update -> Command (+ input noise),
//      mixed into rotor-force commands and held until the next control tick (zero-order hold);
//   2. the wind advanced once, then the force fields evaluated on the current state;
//   3. observers whose period divides k get the SimSample of t_k (state + the inputs applied
//      over [t_k, t_k + dt)): telemetry, rendering, ...;
//   4. motor lag, rotor forces (scaled by the rotor faults in effect at t_k), field forces
//      applied; exactly one Bullet step of dt.
// After the last tick observers get the final state. A diverged state (NaN/Inf, out of bounds)
// stops the run cleanly with status Diverged; an external stop flag gives Interrupted; a
// controller that throws gives ControllerError; a body meeting the ground or another body faster
// than its limit gives Crashed (engine/Impacts.hpp). The setup is immutable; everything that
// moves is one copyable SimState (state() / setState(), engine/SimState.hpp).

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "controllers/Controller.hpp"
#include "engine/AeroFields.hpp"
#include "engine/AeroParams.hpp"
#include "engine/ForceField.hpp"
#include "engine/Impacts.hpp"
#include "engine/Mixer.hpp"
#include "engine/Params.hpp"
#include "engine/RunResult.hpp"
#include "engine/SensorModel.hpp"
#include "engine/SimSample.hpp"
#include "engine/SimState.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {

/// Everything a Simulation is built from (parameters only; no state). With a controller and a
/// reference trajectory it is a whole run: no YAML needed (makeSimulation).
struct SimulationSetup {
  /// The vehicles, indexed as everywhere else (body table, telemetry's vehicle blocks, state).
  /// The engine builds one vehicle and its payload today (a team is built on this list later).
  std::vector<VehicleSetup> vehicles = std::vector<VehicleSetup>(1);
  PayloadParams payload;
  SimulationParams sim;
  SensorParams sensors;  ///< measurement noise, bias, latency, jitter (all off by default)
  AeroParams aero;       ///< wind, gusts, turbulence and drag (all off by default)
};

class Simulation {
 public:
  using Observer = std::function<void(const SimSample&)>;

  /// Builds the whole run: vehicle and payload, sensors, and the wind and drag fields of
  /// setup.aero (turbulence from the seed's "turbulence" stream). Throws std::invalid_argument
  /// for inconsistent rates or non-physical parameters.
  Simulation(const SimulationSetup& setup, std::unique_ptr<Controller> controller,
             std::shared_ptr<const ReferenceTrajectory> reference);
  /// The same with one controller per vehicle, in the order of setup.vehicles.
  Simulation(const SimulationSetup& setup, std::vector<std::unique_ptr<Controller>> controllers,
             std::shared_ptr<const ReferenceTrajectory> reference);
  ~Simulation();

  /// An extra field, evaluated after the scenario's own (it must keep no state of its own:
  /// SimState would not capture it).
  void addForceField(std::unique_ptr<ForceField> field);
  /// `callback` receives a sample every `period_ticks` ticks (and at the end of the run).
  void addObserver(int period_ticks, Observer callback);

  /// Runs to the configured duration, or until divergence or `*stop_requested` becomes true.
  RunResult run(const std::atomic<bool>* stop_requested = nullptr);

  /// Advances one tick; returns false (and sets result()) when the run must stop.
  bool step();
  /// Ends the run now with status Interrupted (observers get the final sample). No-op when
  /// the run has already ended.
  void interrupt();
  bool finished() const { return finished_; }
  /// Status and message so far, with t_end_s and ticks of the current state (wall time is
  /// measured by run()).
  RunResult result() const;

  /// Everything that moves, copied (engine/SimState.hpp).
  SimState state() const;
  /// Restores a state taken from a Simulation built from the same setup; stepping then continues
  /// bit-for-bit as after state(). Throws std::invalid_argument for a state that does not fit.
  void setState(const SimState& state);

  /// Rewrites the random streams of `state`, a state of a Simulation of this setup taken before
  /// its first tick, to those a Simulation built with `seed` starts with: every vehicle's
  /// input-noise, timing-jitter and sensor-noise streams, and the Dryden filters' stream with the
  /// stationary start drawn from it. setState(state) then equals a fresh Simulation of this setup
  /// with `seed`, bit for bit (a reset without rebuilding the bodies; python Simulation.reset).
  /// setup() keeps the seed this Simulation was built with.
  void seedInitialState(std::uint64_t seed, SimState& state) const;

  SimSample sample() const;
  /// The true (noise-free) observation of the current state by vehicle `vehicle`, as its
  /// controller would get it without a sensor model; consumes no random numbers.
  Observation trueObservation(std::size_t vehicle = 0) const;
  /// The same written into `into`, whose vectors keep their storage (no allocation once sized).
  void trueObservation(std::size_t vehicle, Observation& into) const;
  std::int64_t tick() const { return tick_; }
  std::int64_t totalTicks() const { return total_ticks_; }
  double time_s() const { return static_cast<double>(tick_) * dt_s_; }
  const VehicleModel& vehicle() const { return *model_; }
  const SimulationSetup& setup() const { return setup_; }
  std::size_t vehicleCount() const { return vehicles_.size(); }
  const Controller& controller(std::size_t vehicle = 0) const {
    return *vehicles_.at(vehicle).controller;
  }
  const ReferenceTrajectory& reference() const { return *reference_; }
  /// What vehicle `vehicle`'s controller may know of its plant (plantModelFor).
  PlantModel plantModel(std::size_t vehicle = 0) const;

 private:
  struct ObserverEntry {
    int period_ticks;
    Observer callback;
  };
  /// One vehicle's part of the run: its controller, mixer and sensors (built from its setup)
  /// and its state (engine/SimState.hpp VehicleState, kept here unpacked).
  struct VehicleRuntime {
    VehicleRuntime(const VehicleSetup& setup, const SimulationSetup& run, std::size_t index,
                   std::unique_ptr<Controller> law);
    std::unique_ptr<Controller> controller;
    Mixer mixer;
    SensorModel sensors;
    std::mt19937_64 input_noise_rng;
    std::mt19937_64 jitter_rng;
    ActuatorState actuators;
    Observation truth;         ///< controlUpdate's true observation, refilled (not state: scratch)
    double motor_blend = 1.0;  ///< 1 - exp(-dt / tau): the motor lag's step (a parameter)
    std::vector<RotorFault> faults;  ///< its rotor faults (a parameter: they depend on t only)
  };
  void validateSetup() const;
  // The steps of one tick, in order (step()).
  bool updateControllers(double t);  ///< false when a controller threw (the run has ended)
  void applyDueCommands();           ///< the jittered commands whose tick has come
  void accumulateFields(double t);
  void advanceBodies();   ///< motor lag, every force, one physics step
  bool endedByTheStep();  ///< divergence, a crash or a fatal stop ended the run
  void controlUpdate(std::size_t vehicle);
  void fillTrueObservation(std::size_t vehicle, Observation& o) const;
  void fillSample(SimSample& s) const;
  void finish(RunStatus status, std::string message);
  void applyCommand(VehicleRuntime& v, const Command& command);
  /// Motor lag, then the rotor forces as the rotors deliver them over [t_s, t_s + dt) (after
  /// its rotor faults in effect at t_s).
  void applyRotors(VehicleRuntime& v, double t_s);
  void notifyObservers(bool final_sample);
  bool checkDivergence(std::string& why) const;
  /// Counts the contacts' onsets of the last step and ends the run with Crashed when one was
  /// faster than its limit (engine/Impacts.hpp); true then.
  bool checkImpacts();
  /// Kind cable: the largest tension, the slack-to-taut snatches, the first taut time.
  void trackLine();
  /// With a fatal hinge stop: ends the run with RodLimitHit at the stop; true then.
  bool checkRodLimit();

  SimulationSetup setup_;
  double dt_s_;
  std::int64_t total_ticks_;
  std::unique_ptr<VehicleModel> model_;  ///< the bodies: vehicle and payload (Bullet)
  std::vector<VehicleRuntime> vehicles_;
  std::shared_ptr<const ReferenceTrajectory> reference_;
  AeroFields aero_;  ///< the scenario's wind and drag fields
  std::vector<std::unique_ptr<ForceField>> fields_;
  std::vector<ObserverEntry> observers_;
  ImpactCheck impacts_;        ///< the crash rule; its closing speeds are scratch of a step
  GroundContact ground_seen_;  ///< the last step's ground contact (scratch)
  mutable SimSample sample_;   ///< the observers' sample, refilled in place (scratch)
  // State (all of it in SimState).
  std::int64_t tick_ = 0;
  ForceAccumulator accumulator_;
  RunResult result_;
  bool finished_ = false;
  ContactFlags contacts_;  ///< the pairs touching after the last step
  bool line_taut_ = true;  ///< kind cable: the line was taut after the last step
};

/// The controller-facing plant model of vehicle `vehicle`, implied by its parameters (and its
/// layout's authority: engine/Mixer.hpp) and the payload's.
PlantModel plantModelFor(const SimulationSetup& setup, std::size_t vehicle = 0);

/// One whole run from parameters, a controller and a reference (tests, benchmarks, Python).
std::unique_ptr<Simulation> makeSimulation(const SimulationSetup& setup,
                                           std::unique_ptr<Controller> controller,
                                           std::shared_ptr<const ReferenceTrajectory> reference);

}  // namespace slungsim
