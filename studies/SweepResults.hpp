#pragma once
// The merged results table of a sweep: one row per run (in run order) with its id, index, every
// swept value, seed, status, simulated time and every scalar metric of its summary.json,
// including each abrupt stop's (stop1_peak_alpha_rad, ...). Numbers are written in the shortest
// form that reads back to the same double, so the table is byte-identical however the runs were
// scheduled (jobs, shards, resumes).

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "studies/Experiment.hpp"

namespace slungsim {

/// One CSV field, quoted when it holds a comma, quote or newline (RFC 4180).
std::string csvField(const std::string& text);

/// What a sweep folder records of its experiment (DIR/experiment.json): enough to rebuild the
/// table without the experiment file.
/// How a sweep keeps its runs: a folder per run (runs/ID/summary.json, the default), or only
/// each run's results row, appended to one file per shard (SweepRows.hpp).
enum class SweepOutput { Runs, Rows };

struct SweepManifest {
  std::string name, source, base, hash;
  std::vector<std::string> swept_keys;
  bool has_seeds = false;
  SweepOutput output = SweepOutput::Runs;
  std::size_t run_count = 0;
  /// id, index, values, seed (overrides are not needed). Read back only from a runs folder's
  /// experiment.json; a rows folder's lists no runs (its rows carry them).
  std::vector<SweepRun> runs;
};

SweepManifest makeManifest(const Experiment& experiment, const std::vector<SweepRun>& runs);
/// The manifest without its run list (written run by run from `list`), for `output`.
SweepManifest manifestHeader(const RunList& list, const std::string& hash, SweepOutput output);
std::string manifestJson(const SweepManifest& manifest);
/// experiment.json written to `out` run by run from `list` (a runs folder), or without runs (a
/// rows folder): byte for byte manifestJson of the whole manifest.
void writeManifestJson(std::ostream& out, const SweepManifest& header, const RunList& list);
/// Throws ScenarioError naming the file when it is missing or not a sweep's experiment.json.
SweepManifest readManifest(const std::string& experiment_json_path);

/// manifest.csv text: id, index, every swept key, seed.
std::string manifestCsv(const SweepManifest& manifest);
/// The same, run by run from `list`.
void writeManifestCsv(std::ostream& out, const SweepManifest& header, const RunList& list);

/// `write(stream)` into a temporary beside `path`, checked, then renamed to `path`: never a
/// half-written file under its name. Throws std::runtime_error naming the file.
void writeStreamAtomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);
/// The first half of that: the temporary's path, written and checked (removed if `write` throws).
std::string writeStreamToTemporary(const std::string& path,
                                   const std::function<void(std::ostream&)>& write);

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

/// One run's row of results.csv before the columns are laid out: its summary's numbers as cells.
struct ResultRow {
  std::size_t index = 0;
  std::string id;
  std::vector<std::string> values;             ///< the swept values, in swept-key order
  std::string seed, status, simulated_time_s;  ///< cells (status as written in the summary)
  std::vector<std::pair<std::string, std::string>> cells;  ///< column -> cell, metrics, warnings
  std::vector<std::vector<std::pair<std::string, std::string>>> stops;  ///< per stop: field -> cell
};

/// The row of `run` from its summary's text (`file` for messages). Throws as checkSummaryValues.
ResultRow resultRow(const SweepRun& run, const std::string& summary_text, const std::string& file);

/// results.csv from `count` rows in run order: `row(i)` is called twice for each i, once for the
/// columns (the union of every row's metric names in first-seen order, then the stops'), once to
/// write, so memory does not grow with the run count.
void writeResultsCsv(std::ostream& out, const std::vector<std::string>& swept_keys,
                     std::size_t count, const std::function<ResultRow(std::size_t)>& row);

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
  std::vector<std::string> torn;        ///< rows files whose last line is incomplete (ignored)
  std::size_t missing_count = 0;        ///< all missing runs (`missing` lists at most 20 of rows)
  std::size_t complete = 0;             ///< runs with a usable row or summary
  std::string results_path;             ///< written when every run has a complete summary
};

/// Merges shard folders of one experiment into OUT: OUT/results.csv, and OUT/runs/ID for every
/// run (hard links to the copy used, or copies across file systems), so that OUT is a whole
/// sweep folder (`render --from OUT/runs/ID`, `--resume`). Throws ScenarioError when the folders
/// hold different experiments (their hashes differ) or are not sweep folders, or as resultsCsv.
MergeReport mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace slungsim
