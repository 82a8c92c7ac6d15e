#pragma once
// The merged results table of a sweep: one row per run (in run order) with its id, index, every
// swept value, seed, status, simulated time and every scalar metric of its summary.json,
// including each abrupt stop's (stop1_peak_alpha_rad, ...). Numbers are written in the shortest
// form that reads back to the same double, so the table is byte-identical however the runs were
// scheduled (jobs, shards, resumes).

#include <string>
#include <vector>

#include "studies/Experiment.hpp"

namespace slungsim {

/// One CSV field, quoted when it holds a comma, quote or newline (RFC 4180).
std::string csvField(const std::string& text);

/// What a sweep folder records of its experiment (DIR/experiment.json): enough to rebuild the
/// table without the experiment file.
struct SweepManifest {
  std::string name, source, base, hash;
  std::vector<std::string> swept_keys;
  bool has_seeds = false;
  std::vector<SweepRun> runs;  ///< id, index, values, seed (overrides are not needed)
};

SweepManifest makeManifest(const Experiment& experiment, const std::vector<SweepRun>& runs);
std::string manifestJson(const SweepManifest& manifest);
/// Throws ScenarioError naming the file when it is missing or not a sweep's experiment.json.
SweepManifest readManifest(const std::string& experiment_json_path);

/// manifest.csv text: id, index, every swept key, seed.
std::string manifestCsv(const SweepManifest& manifest);

/// results.csv text from the runs' summary.json texts (same order as manifest.runs).
std::string resultsCsv(const SweepManifest& manifest, const std::vector<std::string>& summary_json);

struct MergeReport {
  std::vector<std::string> missing;     ///< run ids with no complete summary in any folder
  std::vector<std::string> duplicated;  ///< run ids complete in more than one folder
  std::string results_path;             ///< written when nothing is missing
};

/// Merges shard folders of one experiment into OUT/results.csv. Throws ScenarioError when the
/// folders hold different experiments (their hashes differ) or are not sweep folders.
MergeReport mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace slungsim
