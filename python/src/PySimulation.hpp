#pragma once
// The Python face of one run: a Scenario, the engine Simulation built from it (the same
// buildSimulation path as the CLI, or a Python controller in the same fixed-rate callback), the
// logged samples, and the summary in exactly the CLI's summary.json form.
//
// Stepping releases the GIL; it is taken back at every control tick (to call a Python law, and to
// check for Ctrl-C: KeyboardInterrupt ends the run as "interrupted" and is raised again, with the
// telemetry up to then kept).
//
// step(), runUntil(), state() and setState() act at tick boundaries: called while the simulation
// steps (from inside its own Python controller, which runs in the middle of a tick, or from
// another thread) they throw std::runtime_error, which inside a controller ends the run as
// controller_error like any exception there.
//
// A state carries the fingerprint of the scenario it came from (ScenarioFingerprint.hpp);
// setState() refuses another's, naming the keys that differ.
//
// reset(seed) goes back to tick 0 without rebuilding the bodies: it restores the state taken
// when the Simulation was built, with the random streams of `seed` (Simulation::
// seedInitialState), so it equals a freshly built Simulation of that seed bit for bit.
//
// An environment's Simulation (slungsim.env) is built with a HeldAction: its law is C++ and
// holds the action envStep() sets, so a step of the environment calls no Python and allocates
// nothing (the observation is written into the caller's buffer, the telemetry rows reuse the
// storage of the previous episode's).

#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/SimState.hpp"
#include "engine/Simulation.hpp"
#include "python/src/ScenarioFingerprint.hpp"
#include "worlds/Scenario.hpp"

namespace slungsim::python {

class PythonController;

/// slungsim._core.HeldAction: an environment's action bounds (low, high: thrust_N and the three
/// torques). A Simulation built with one holds the action envStep() sets, clipped to them.
struct HeldAction {
  std::array<double, 4> low{};
  std::array<double, 4> high{};
};

/// What envStep() reports besides the observation.
struct EnvStepResult {
  enum Status { kRunning = 0, kTruncated = 1, kTerminated = 2, kBadAction = 3 };
  Status status = kRunning;
  bool clipped = false;
  double reward = 0.0;
  double tracking_error_m = 0.0;
  double alpha_rad = 0.0;  ///< as observed (before a non-finite value is written as 0)
  double beta_rad = 0.0;
  double time_s = 0.0;
};

/// The number of values envStep() writes: slungsim.env's observation.
inline constexpr int kEnvObservationSize = 17;

/// slungsim.State: the engine's snapshot and the fingerprint of the scenario it was taken from.
struct PyState {
  SimState state;
  std::shared_ptr<const ScenarioFingerprint> origin;  ///< shared: a fingerprint never changes
};

class PySimulation {
 public:
  /// `controller`: None (the scenario's), a registered name, or a Python law (PythonController).
  /// A HeldAction builds an environment's Simulation (envStep()).
  PySimulation(const Scenario& scenario, pybind11::object controller);
  ~PySimulation();

  /// Advances up to `ticks` physics ticks; false once the run has ended.
  bool step(std::int64_t ticks);
  /// Runs to `until_s` (default: the scenario's duration) or the end of the run.
  void runUntil(std::optional<double> until_s);

  double time_s() const { return sim_->time_s(); }
  std::int64_t tick() const { return sim_->tick(); }
  std::int64_t totalTicks() const { return sim_->totalTicks(); }
  bool finished() const { return sim_->finished(); }
  RunResult result() const;
  Observation observation() const { return sim_->trueObservation(); }
  Reference reference() const { return sim_->reference().at(sim_->time_s()); }
  PlantModel plant() const { return sim_->plantModel(); }
  const Scenario& scenario() const { return scenario_; }
  const std::string& controllerName() const { return controller_name_; }

  PyState state() const;
  /// Restores `state`; the telemetry keeps the rows logged before the state's tick. Throws
  /// std::invalid_argument if the state comes from another scenario (fingerprints differ).
  void setState(const PyState& state);
  const ScenarioFingerprint& fingerprint() const { return *fingerprint_; }

  /// Back to tick 0 as a Simulation freshly built from this scenario with `seed` (default: the
  /// last seed) would be, bit for bit, without rebuilding the bodies. The telemetry is emptied;
  /// a Python law's reset() is called (as when it is built), a C++ law restored.
  void reset(std::optional<std::uint64_t> seed);
  std::uint64_t seed() const { return scenario_.setup.sim.seed; }

  /// One step of slungsim.env: `action` (thrust_N, three torques; non-finite: kBadAction, nothing
  /// stepped) clipped to the HeldAction's bounds and held for one control period (and the final
  /// tick when the duration is reached), then the observation written into `observation`
  /// (kEnvObservationSize values; non-finite values as 0) and the reward with `swing_weight`.
  /// Throws std::logic_error without a HeldAction, std::runtime_error once the run has ended.
  EnvStepResult envStep(const double* action, double swing_weight, double* observation);
  /// The environment's observation now (envStep()'s), |p - p_ref| [m], alpha and beta.
  EnvStepResult envObservation(double* observation);

  /// One NumPy array per telemetry column (telemetryColumns() order), built in one pass each.
  pybind11::dict telemetry() const;
  /// summary.json text of the run so far.
  std::string summaryJson() const;
  /// The fully resolved scenario as a run folder's scenario.yaml holds it (worlds/
  /// ScenarioSchema.hpp); a Python law is not in it (the scenario's own controller is).
  std::string scenarioYaml() const;

 private:
  void advance(std::int64_t ticks);
  /// Throws std::runtime_error naming `call` while the simulation steps.
  void requireTickBoundary(const char* call) const;

  Scenario scenario_;
  std::shared_ptr<const ScenarioFingerprint> fingerprint_;
  bool stepping_ = false;  ///< inside advance(): the controller may be running
  std::unique_ptr<Simulation> sim_;
  PythonController* python_law_ = nullptr;  ///< owned by sim_, when the law is Python
  class HeldActionLaw;
  HeldActionLaw* held_law_ = nullptr;  ///< owned by sim_, in an environment's Simulation
  HeldAction bounds_;
  std::string controller_name_;
  SimState initial_;  ///< the state before the first tick, with the last seed's streams
  /// The logged samples are samples_[0, logged_): the rest keep their storage for reuse.
  std::vector<SimSample> samples_;
  std::size_t logged_ = 0;
  Observation truth_;  ///< envObservation()'s scratch (its vectors keep their storage)
  double wall_time_s_ = 0.0;
};

}  // namespace slungsim::python
