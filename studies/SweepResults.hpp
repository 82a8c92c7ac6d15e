#pragma once
// The merged results table of a sweep: one row per run (in run order) with its id, index, every
// swept value, seed, status, simulated time and every scalar metric of its summary.json,
// including each abrupt stop's (stop1_peak_alpha_rad, ...). Numbers are written in the shortest
// form that reads back to the same double, so the table is byte-identical however the runs were
// scheduled (jobs, shards, resumes).

#include <optional>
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

/// What a sweep folder holds of one run: DIR/runs/ID/summary.json.
struct RunSummary {
  enum class State {
    Missing,   ///< no summary.json (the run has not finished there)
    Complete,  ///< this run's summary, of this experiment
    Corrupt,   ///< a file that is not valid JSON, or not this run's summary
  };
  State state = State::Missing;
  std::string path;    ///< DIR/runs/ID/summary.json
  std::string text;    ///< the file's text (Complete)
  std::string reason;  ///< Corrupt: the JSON error, or what is not this run's
};

RunSummary readRunSummary(const std::string& out_dir, const SweepRun& run,
                          const std::string& experiment_hash);

/// Throws ScenarioError (the file, the key, the value) if a number of the table (seed,
/// simulated_time_s, a metric or warning) is neither a finite number nor null.
void checkSummaryValues(const RunSummary& complete_summary);

/// results.csv text from the runs' complete summaries (same order as manifest.runs); a null
/// metric is an empty cell. Throws as checkSummaryValues does.
std::string resultsCsv(const SweepManifest& manifest, const std::vector<RunSummary>& summaries);

/// One number of a summary as results.csv tabulates it: its column (alpha_peak_rad,
/// final_position_m_x, warnings_..., stop1_peak_alpha_rad, ...), its key in the file, its value
/// (nothing for null; a warning's flag is 1 or 0).
struct SummaryNumber {
  std::string column, key;
  std::optional<double> value;
};

/// The numbers of one summary.json's text that its results.csv row holds, in the table's order
/// (metrics, warnings, then each abrupt stop's); `file` names it in errors. Throws ScenarioError
/// as checkSummaryValues does, or for text that is not JSON.
std::vector<SummaryNumber> summaryNumbers(const std::string& summary_text, const std::string& file);

struct MergeReport {
  std::vector<std::string> missing;     ///< run ids with no summary in any folder
  std::vector<std::string> corrupt;     ///< "FILE: reason" for every corrupt summary found
  std::vector<std::string> unusable;    ///< run ids whose only summaries are corrupt
  std::vector<std::string> duplicated;  ///< run ids complete in more than one folder
  std::string results_path;             ///< written when every run has a complete summary
};

/// Merges shard folders of one experiment into OUT: OUT/results.csv, and OUT/runs/ID for every
/// run (hard links to the copy used, or copies across file systems), so that OUT is a whole
/// sweep folder (`render --from OUT/runs/ID`, `--resume`). Throws ScenarioError when the folders
/// hold different experiments (their hashes differ) or are not sweep folders, or as resultsCsv.
MergeReport mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace slungsim
