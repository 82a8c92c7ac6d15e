#include "python/src/PySimulation.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "engine/Telemetry.hpp"
#include "python/src/PythonController.hpp"
#include "worlds/ScenarioRunner.hpp"
#include "worlds/ScenarioSchema.hpp"
#include "worlds/Sha256.hpp"

namespace py = pybind11;

namespace slungsim::python {

/// An environment's law: the action envStep() set, held. Its command is the agent's input, not
/// state of the law (clone() is null: setState leaves it; the command in effect is in SimState).
class PySimulation::HeldActionLaw final : public Controller {
 public:
  Command update(const Observation&, const Reference&) override { return command; }
  void reset() override { command = Command{}; }
  std::string_view name() const override { return "python:slungsim.env.SlungLoadEnv"; }
  Command command;
};

PySimulation::PySimulation(const Scenario& scenario, py::object controller) : scenario_(scenario) {
  if (py::isinstance<HeldAction>(controller)) {
    bounds_ = controller.cast<HeldAction>();
    auto law = std::make_unique<HeldActionLaw>();
    held_law_ = law.get();
    controller_name_ = std::string(law->name());
    sim_ = makeSimulation(scenario_.setup, std::move(law), makeReference(scenario_.reference));
  } else if (controller.is_none() || py::isinstance<py::str>(controller)) {
    if (!controller.is_none()) {
      const std::string name = controller.cast<std::string>();
      if (name != scenario_.controller.name) {
        // Another registered law: its own defaults (the scenario's preset and gains are for
        // the scenario's law).
        scenario_.controller.name = name;
        scenario_.controller.preset.clear();
        scenario_.controller.gains.clear();
      }
    }
    sim_ = buildSimulation(scenario_);
    controller_name_ = std::string(sim_->controller().name());
  } else {
    auto law = std::make_unique<PythonController>(controller);
    python_law_ = law.get();
    controller_name_ = law->name();
    sim_ = makeSimulation(scenario_.setup, std::move(law), makeReference(scenario_.reference));
  }
  fingerprint_ = std::make_shared<const ScenarioFingerprint>(
      scenarioFingerprint(scenario_, python_law_ != nullptr || held_law_ != nullptr));
  // A row reuses the storage of the one logged there in an earlier episode (copy-assignment).
  sim_->addObserver(scenario_.setup.sim.rates.log_period_ticks, [this](const SimSample& s) {
    if (logged_ < samples_.size()) {
      samples_[logged_] = s;
    } else {
      samples_.push_back(s);
    }
    ++logged_;
  });
  initial_ = sim_->state();
}

PySimulation::~PySimulation() = default;

void PySimulation::requireTickBoundary(const char* call) const {
  if (!stepping_) return;
  throw std::runtime_error(
      std::string("Simulation.") + call +
      "() cannot be called from inside its controller (nor from another thread while it "
      "steps): the controller runs in the middle of a tick, where no state can be taken, "
      "restored or stepped; call it between step() / run() calls");
}

void PySimulation::advance(std::int64_t ticks) {
  stepping_ = true;
  struct EndStepping {
    bool& flag;
    ~EndStepping() { flag = false; }
  } end_stepping{stepping_};
  const std::int64_t period = scenario_.setup.sim.rates.control_period_ticks;
  const auto start = std::chrono::steady_clock::now();
  std::int64_t done = 0;
  while (done < ticks && !sim_->finished()) {
    // Up to the next control tick (where a Python law may run and Ctrl-C is checked).
    const std::int64_t chunk = std::min(ticks - done, period - sim_->tick() % period);
    {
      std::optional<py::gil_scoped_release> no_gil;
      if (chunk > 1 || python_law_ == nullptr) no_gil.emplace();
      for (std::int64_t i = 0; i < chunk; ++i, ++done) {
        if (!sim_->step()) break;
      }
    }
    const bool interrupted_in_law = python_law_ != nullptr && python_law_->takeInterrupt();
    if (interrupted_in_law || PyErr_CheckSignals() != 0) {
      sim_->interrupt();
      wall_time_s_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (interrupted_in_law) PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }
  wall_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool PySimulation::step(std::int64_t ticks) {
  requireTickBoundary("step");
  if (ticks < 0) throw std::invalid_argument("ticks must be >= 0, got " + std::to_string(ticks));
  advance(ticks);
  return !sim_->finished();
}

void PySimulation::runUntil(std::optional<double> until_s) {
  requireTickBoundary("run");
  std::int64_t until_tick = sim_->totalTicks();
  if (until_s) {
    if (!std::isfinite(*until_s) || *until_s < 0) {
      throw std::invalid_argument("until_s must be finite and >= 0, got " +
                                  std::to_string(*until_s));
    }
    const double ticks = std::round(*until_s * scenario_.setup.sim.rates.physics_rate_hz);
    until_tick = std::min<std::int64_t>(sim_->totalTicks(), static_cast<std::int64_t>(ticks));
  }
  // The last step (tick == total) is the one that completes the run and logs the final sample.
  const std::int64_t extra = until_tick == sim_->totalTicks() ? 1 : 0;
  advance(std::max<std::int64_t>(0, until_tick - sim_->tick()) + extra);
}

RunResult PySimulation::result() const {
  RunResult r = sim_->result();
  r.wall_time_s = wall_time_s_;
  return r;
}

PyState PySimulation::state() const {
  requireTickBoundary("state");
  return {sim_->state(), fingerprint_};
}

void PySimulation::setState(const PyState& from) {
  requireTickBoundary("set_state");
  if (from.origin != fingerprint_ && from.origin->parameters != fingerprint_->parameters) {
    throw std::invalid_argument("the state comes from another scenario (its fingerprint " +
                                from.origin->hash + ", this Simulation's " + fingerprint_->hash +
                                "): " + fingerprintDifference(*fingerprint_, *from.origin));
  }
  const SimState& state = from.state;
  sim_->setState(state);
  // The rows of this trajectory up to the state: a finished state already logged its final row.
  const std::int64_t first_dropped = state.finished ? state.tick + 1 : state.tick;
  const auto logged = samples_.begin() + static_cast<std::ptrdiff_t>(logged_);
  logged_ = static_cast<std::size_t>(
      std::find_if(samples_.begin(), logged,
                   [&](const SimSample& s) { return s.tick >= first_dropped; }) -
      samples_.begin());
}

void PySimulation::reset(std::optional<std::uint64_t> seed) {
  requireTickBoundary("reset");
  if (seed) {
    sim_->seedInitialState(*seed, initial_);
    scenario_.setup.sim.seed = *seed;
  }
  sim_->setState(initial_);
  // As when the Simulation is built: a law that setState leaves as it is (no copy of its state)
  // is reset.
  if (python_law_ != nullptr) python_law_->reset();
  if (held_law_ != nullptr) held_law_->reset();
  logged_ = 0;
  wall_time_s_ = 0.0;
}

EnvStepResult PySimulation::envObservation(double* out) {
  EnvStepResult r;
  sim_->trueObservation(0, truth_);
  const Reference ref = sim_->reference().at(sim_->time_s());
  const Eigen::Vector3d e_p = truth_.p_W - ref.p_W;
  const Eigen::Vector3d e_v = truth_.v_W - ref.v_W;
  const Observation& o = truth_;
  const double values[kEnvObservationSize] = {
      e_p.x(),    e_p.y(),          e_p.z(),    e_v.x(),     e_v.y(),
      e_v.z(),    o.q_WB.w(),       o.q_WB.x(), o.q_WB.y(),  o.q_WB.z(),
      o.w_B.x(),  o.w_B.y(),        o.w_B.z(),  o.alpha_rad, o.alpha_rate_rad_s,
      o.beta_rad, o.beta_rate_rad_s};
  // A diverged state: a finite observation (non-finite values as 0).
  for (int i = 0; i < kEnvObservationSize; ++i) out[i] = std::isfinite(values[i]) ? values[i] : 0.0;
  r.tracking_error_m = e_p.norm();
  r.alpha_rad = o.alpha_rad;
  r.beta_rad = o.beta_rad;
  r.time_s = sim_->time_s();
  return r;
}

EnvStepResult PySimulation::envStep(const double* action, double swing_weight, double* out) {
  requireTickBoundary("step");
  if (held_law_ == nullptr) {
    throw std::logic_error("this Simulation was not built with a HeldAction (slungsim.env)");
  }
  if (sim_->finished()) throw std::runtime_error("the episode has ended: call reset()");
  double clipped[4];
  bool any_clipped = false;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(action[i])) {
      EnvStepResult bad;
      bad.status = EnvStepResult::kBadAction;
      return bad;
    }
    clipped[i] = std::min(std::max(action[i], bounds_.low[i]), bounds_.high[i]);
    any_clipped = any_clipped || clipped[i] != action[i];
  }
  held_law_->command.thrust_N = clipped[0];
  held_law_->command.torque_B_Nm = Eigen::Vector3d(clipped[1], clipped[2], clipped[3]);
  advance(scenario_.setup.sim.rates.control_period_ticks);
  // The end of the scenario: the last tick completes the run (and logs the final sample).
  if (!sim_->finished() && sim_->tick() >= sim_->totalTicks()) advance(1);
  EnvStepResult r = envObservation(out);
  r.clipped = any_clipped;
  const double swing = out[13] * out[13] + out[15] * out[15];
  r.reward = -((out[0] * out[0] + out[1] * out[1] + out[2] * out[2]) + swing_weight * swing);
  if (sim_->finished()) {
    r.status = sim_->result().status == RunStatus::Completed ? EnvStepResult::kTruncated
                                                             : EnvStepResult::kTerminated;
  }
  return r;
}

py::dict PySimulation::telemetry() const {
  py::dict columns;
  const auto n = static_cast<py::ssize_t>(logged_);
  for (const TelemetryColumn& c : telemetryColumns(scenario_.setup.payload)) {
    py::array_t<double> values(n);
    double* out = values.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) out[i] = c.value(samples_[static_cast<std::size_t>(i)]);
    columns[py::str(c.name)] = std::move(values);
  }
  return columns;
}

std::string PySimulation::summaryJson() const {
  MetricsAccumulator metrics = metricsAccumulatorFor(scenario_, sim_->reference());
  for (std::size_t i = 0; i < logged_; ++i) metrics.add(samples_[i]);
  RunOutput out;
  out.result = result();
  out.metrics = metrics.result();
  out.controller_name = controller_name_;
  out.scenario_sha256 = sha256Hex(scenarioYaml());  // as a run folder's summary records it
  return slungsim::summaryJson(scenario_, out);
}

std::string PySimulation::scenarioYaml() const {
  return resolvedScenarioYaml(scenario_);
}

}  // namespace slungsim::python
