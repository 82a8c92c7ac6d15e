#pragma once
// Builds a Simulation from a Scenario, runs it with telemetry, computes the metrics and writes
// DIR/telemetry.csv and DIR/summary.json atomically. Used by the CLI, studies and reproduce.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/Metrics.hpp"
#include "engine/Simulation.hpp"
#include "engine/Telemetry.hpp"
#include "worlds/Scenario.hpp"

namespace slungsim {

struct RunOptions {
  std::string out_dir;  ///< empty: write nothing
  const std::atomic<bool>* stop_requested = nullptr;
  /// Extra observers (e.g. a video recorder) with their period in ticks.
  std::vector<std::pair<int, Simulation::Observer>> observers;
  MetricsOptions metrics;
};

struct RunOutput {
  RunResult result;
  Telemetry telemetry;
  Metrics metrics;
  std::string controller_name;
};

/// The pieces of a run, built but not yet run (for callers that need to attach things).
std::unique_ptr<Simulation> buildSimulation(const Scenario& scenario);

/// Throws std::invalid_argument for parameters the engine rejects.
RunOutput runScenario(const Scenario& scenario, const RunOptions& options = {});

/// summary.json text for a finished run.
std::string summaryJson(const Scenario& scenario, const RunOutput& output);

}  // namespace slungsim
