#pragma once
// The one fixed-step loop (DESIGN.md). Tick k, at t_k = k dt:
//   1. every control_period_ticks: Observation -> Controller::update -> Command (+ input noise),
//      mixed into rotor-force commands and held until the next control tick (zero-order hold);
//   2. force fields evaluated on the current state (wind advanced once per tick);
//   3. observers whose period divides k get the SimSample of t_k (state + the inputs applied
//      over [t_k, t_k + dt)): telemetry, rendering, ...;
//   4. motor lag, rotor forces, field forces applied; exactly one Bullet step of dt.
// After the last tick observers get the final state. A diverged state (NaN/Inf, out of bounds)
// stops the run cleanly with status Diverged; an external stop flag gives Interrupted.

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "controllers/Controller.hpp"
#include "engine/ForceField.hpp"
#include "engine/Mixer.hpp"
#include "engine/Params.hpp"
#include "engine/RunResult.hpp"
#include "engine/SensorModel.hpp"
#include "engine/SimSample.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {

/// Everything a Simulation is built from (parameters only; no state).
struct SimulationSetup {
  VehicleParams vehicle;
  PayloadParams payload;
  SimulationParams sim;
  InitialState initial;
  SensorParams sensors;  ///< measurement noise, bias, latency, jitter (all off by default)
};

class Simulation {
 public:
  using Observer = std::function<void(const SimSample&)>;
  /// Called once per tick before the fields are evaluated (e.g. to advance turbulence).
  using TickHook = std::function<void(double t_s)>;

  /// Throws std::invalid_argument for inconsistent rates or non-physical parameters.
  Simulation(const SimulationSetup& setup, std::unique_ptr<Controller> controller,
             std::shared_ptr<const ReferenceTrajectory> reference);
  ~Simulation();

  void addForceField(std::unique_ptr<ForceField> field);
  void addTickHook(TickHook hook);
  /// `callback` receives a sample every `period_ticks` ticks (and at the end of the run).
  void addObserver(int period_ticks, Observer callback);

  /// Runs to the configured duration, or until divergence or `*stop_requested` becomes true.
  RunResult run(const std::atomic<bool>* stop_requested = nullptr);

  /// Advances one tick; returns false (and sets result()) when the run must stop.
  bool step();
  SimSample sample() const;
  std::int64_t tick() const { return tick_; }
  std::int64_t totalTicks() const { return total_ticks_; }
  double time_s() const { return static_cast<double>(tick_) * dt_s_; }
  const VehicleModel& vehicle() const { return *vehicle_; }
  const SimulationSetup& setup() const { return setup_; }
  const Controller& controller() const { return *controller_; }
  const ReferenceTrajectory& reference() const { return *reference_; }
  PlantModel plantModel() const;

 private:
  struct ObserverEntry {
    int period_ticks;
    Observer callback;
  };
  void controlUpdate();
  void applyCommand(const Command& command);
  void notifyObservers(bool final_sample);
  bool checkDivergence(std::string& why) const;

  SimulationSetup setup_;
  double dt_s_;
  std::int64_t total_ticks_;
  std::unique_ptr<VehicleModel> vehicle_;
  std::unique_ptr<Controller> controller_;
  std::shared_ptr<const ReferenceTrajectory> reference_;
  Mixer mixer_;
  std::vector<std::unique_ptr<ForceField>> fields_;
  std::vector<TickHook> tick_hooks_;
  std::vector<ObserverEntry> observers_;
  std::mt19937_64 input_noise_rng_;
  std::mt19937_64 jitter_rng_;
  SensorModel sensors_;
  // State.
  std::int64_t tick_ = 0;
  bool first_command_ = true;
  Command held_command_;
  std::array<double, 4> rotor_command_N_{};
  // A command computed but not yet in effect (timing jitter).
  bool command_pending_ = false;
  std::int64_t pending_apply_tick_ = 0;
  Command pending_command_;
  std::array<double, 4> rotor_force_N_{};
  ForceAccumulator accumulator_;
  RunResult result_;
  bool finished_ = false;
};

/// The controller-facing plant model implied by vehicle and payload parameters.
PlantModel plantModelFor(const SimulationSetup& setup);

}  // namespace slungsim
