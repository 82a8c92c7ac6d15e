#pragma once
// Builds a Simulation from a Scenario, runs it with telemetry, computes the metrics and writes
// DIR/telemetry.csv, DIR/scenario.yaml (the fully resolved scenario) and DIR/summary.json (with
// the SHA-256 of scenario.yaml). Used by the CLI, studies and reproduce. Telemetry is
// streamed to a temporary while the run goes and the metrics are accumulated sample by sample,
// so with keep_samples = false memory stays bounded for any duration; the files are renamed
// into DIR together under a lock on DIR (a complete, consistent set; engine/OutputFiles.hpp).

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/Metrics.hpp"
#include "engine/MetricsAccumulator.hpp"
#include "engine/Simulation.hpp"
#include "engine/Telemetry.hpp"
#include "worlds/Scenario.hpp"

namespace slungsim {

struct RunOptions {
  std::string out_dir;  ///< empty: write nothing
  /// Keep every logged sample in RunOutput::telemetry (for analysis in code). The CLI turns it
  /// off: memory then does not grow with the duration.
  bool keep_samples = true;
  /// Write DIR/telemetry.csv (the summary is always written when out_dir is set).
  bool write_telemetry = true;
  /// Extra key/values recorded in summary.json under "labels" (a sweep's run id, ...).
  std::vector<std::pair<std::string, std::string>> labels;
  const std::atomic<bool>* stop_requested = nullptr;
  /// Extra observers (e.g. a video recorder) with their period in ticks.
  std::vector<std::pair<int, Simulation::Observer>> observers;
  MetricsOptions metrics;
};

struct RunOutput {
  RunResult result;
  Telemetry telemetry;  ///< the logged samples when RunOptions::keep_samples
  Metrics metrics;
  std::string controller_name;
  /// For a payload other than the rod: what the controller assumes of it (ControllerEntry::
  /// payload_model_note), empty when nothing.
  std::string controller_note;
  /// SHA-256 of the run folder's scenario.yaml (empty when the run wrote no folder).
  std::string scenario_sha256;
};

/// The resolved scenario's file in a run folder (ScenarioSchema.hpp: resolvedScenarioYaml):
/// `slungsim run DIR/scenario.yaml` runs the same run again, byte for byte.
inline constexpr const char* kScenarioFile = "scenario.yaml";

/// The pieces of a run, built but not yet run (for callers that need to attach things).
std::unique_ptr<Simulation> buildSimulation(const Scenario& scenario);

/// The metrics of a run of `scenario` as summary.json reports them (its abrupt stops, its rotor
/// limit), for samples added one by one.
MetricsAccumulator metricsAccumulatorFor(const Scenario& scenario,
                                         const ReferenceTrajectory& reference,
                                         const MetricsOptions& options = {});

/// Throws std::invalid_argument for parameters the engine rejects.
RunOutput runScenario(const Scenario& scenario, const RunOptions& options = {});

/// summary.json text for a finished run.
std::string summaryJson(const Scenario& scenario, const RunOutput& output,
                        const std::vector<std::pair<std::string, std::string>>& labels = {});

}  // namespace slungsim
