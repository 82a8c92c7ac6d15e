#pragma once
// Runs an experiment's runs (or one shard of them) into an output folder:
//   DIR/experiment.json   name, source, base, hash, run count, swept keys
//   DIR/manifest.csv      id, index, every swept value, seed
//   DIR/runs/ID/          summary.json (+ telemetry.csv when the experiment keeps it)
//   DIR/results.csv       one row per run (SweepResults.hpp), once every run is complete
// or, with SweepOutput::Rows, instead of manifest.csv and runs/: DIR/rows-K-of-N.jsonl, each
// run's results row appended as it finishes (SweepRows.hpp).
// The run list is never held: a shard makes (and validates) only its own runs from their indices
// (RunList), hands them to the workers through a pipeline of a few runs in flight, and writes
// the folder's files and results.csv run by run, so memory does not grow with the run count.
// Runs go to a fixed number of worker threads (oneTBB). A diverged or rod-limit run is a row
// with its status. A stop request (Ctrl-C) lets the runs in flight finish and starts no more;
// every completed run stays valid and `resume` completes the rest. A resume runs a corrupt
// summary's run again and refuses (ScenarioError, before running anything) a complete one whose
// numbers are not numbers (checkSummaryValues).

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "studies/Experiment.hpp"
#include "studies/SweepResults.hpp"

namespace slungsim {

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;
  int shard_index = 0;  ///< runs with index % shard_count == shard_index
  int shard_count = 1;
  bool resume = false;  ///< skip runs whose summary (or row) is complete
  SweepOutput output = SweepOutput::Runs;
  const std::atomic<bool>* stop_requested = nullptr;
  /// Called (from one thread at a time) after every finished run.
  std::function<void(std::size_t done, std::size_t total)> on_progress;
};

struct SweepReport {
  std::size_t in_shard = 0;  ///< runs this shard owns
  std::size_t ran = 0, skipped = 0, remaining = 0;
  std::map<std::string, std::size_t> statuses;  ///< status -> count, over the runs made now
  bool interrupted = false;
  bool wrote_results = false;          ///< results.csv (whole experiment complete in this folder)
  std::size_t complete_in_folder = 0;  ///< runs of the whole experiment complete in the folder
  std::vector<std::string> corrupt;    ///< "FILE: reason" of corrupt summaries run again
  double wall_time_s = 0.0;
};

/// Loads the scenario of every run of shard K of N (index % N == K) with its overrides and builds
/// its simulation, without running; and checks that no two runs of the whole experiment are the
/// same (RunList::firstRepeatedRun, one pass over the random draws). Throws ScenarioError naming
/// the experiment file's key and the run for the first bad one. `on_run` counts the runs loaded.
void validateRuns(const RunList& runs, int shard_index = 0, int shard_count = 1,
                  const std::function<void(std::size_t index)>& on_run = {});
/// Every run of `runs` (expandRuns(experiment)).
void validateRuns(const Experiment& experiment, const std::vector<SweepRun>& runs);

/// Throws ScenarioError if DIR holds a different experiment (or the same one kept the other way,
/// --output), std::runtime_error on I/O failure.
SweepReport runSweep(const RunList& runs, const SweepOptions& options);
/// The same for `runs` = expandRuns(experiment).
SweepReport runSweep(const Experiment& experiment, const std::vector<SweepRun>& runs,
                     const SweepOptions& options);

/// Throws ScenarioError if DIR/experiment.json exists and is another experiment's (hash).
void refuseOtherExperiment(const std::string& out_dir, const std::string& name,
                           const std::string& hash);

/// True if DIR/runs/ID/summary.json is complete and belongs to this experiment and run
/// (readRunSummary, SweepResults.hpp).
bool runIsComplete(const std::string& out_dir, const SweepRun& run, const std::string& hash);

/// Parses "K/N" (0 <= K < N) or "slurm" (SLURM_ARRAY_TASK_ID, _COUNT, _MIN, _MAX from `env`).
/// Throws std::invalid_argument with the reason.
std::pair<int, int> parseShard(const std::string& text,
                               const std::function<const char*(const char*)>& env);

}  // namespace slungsim
