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

#include <pybind11/pybind11.h>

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

/// slungsim.State: the engine's snapshot and the fingerprint of the scenario it was taken from.
struct PyState {
  SimState state;
  std::shared_ptr<const ScenarioFingerprint> origin;  ///< shared: a fingerprint never changes
};

class PySimulation {
 public:
  /// `controller`: None (the scenario's), a registered name, or a Python law (PythonController).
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
  std::string controller_name_;
  std::vector<SimSample> samples_;
  double wall_time_s_ = 0.0;
};

}  // namespace slungsim::python
