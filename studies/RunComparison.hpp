#pragma once
// `slungsim compare RUN_DIR...`: finished runs side by side. Each run folder (a `run`, a
// `render`, or a sweep's DIR/runs/ID) is read from its summary.json: scenario, overrides, status,
// simulated time and every number results.csv would tabulate of it (studies/SweepResults.hpp:
// summaryNumbers), so a comparison and a sweep's table name their columns alike. The differences
// are taken against the first run: absolute (v - v1) and relative ((v - v1) / |v1|, none when
// v1 = 0 or either value is missing). Output as an aligned terminal table, CSV or Markdown.
//
// Labels (runLabels, also the panes' of `render --compare`): a run's overrides that not every
// compared run shares, preceded by its scenario when the scenarios differ, joined by ", ";
// a run with neither is labelled by its folder name; labels that still coincide get their
// folder name appended in brackets.

#include <optional>
#include <string>
#include <vector>

namespace slungsim {

/// What a run's summary says it was: folder, scenario, overrides ("key=value", as --set).
struct RunIdentity {
  std::string dir;  ///< the folder as given
  std::string scenario;
  std::vector<std::string> overrides;
};

/// The summary of one run folder, read for comparison.
struct ComparedRun {
  RunIdentity identity;
  std::string status;
  std::optional<double> simulated_time_s;
  std::vector<std::string> columns;           ///< results.csv's metric columns, in its order
  std::vector<std::optional<double>> values;  ///< one per column (nothing = null)
};

/// Reads DIR/summary.json. Throws ScenarioError naming the folder or file (and the key) when the
/// folder or its summary is missing or is not a run's summary.
ComparedRun readComparedRun(const std::string& run_dir);

/// One label per run (rules above). `runs` may hold any number of runs.
std::vector<std::string> runLabels(const std::vector<RunIdentity>& runs);

struct ComparisonRow {
  std::string metric;
  std::vector<std::optional<double>> values;  ///< one per run
};

struct RunComparison {
  std::vector<std::string> labels, dirs, statuses;
  /// simulated_time_s, then the union of the runs' metric columns in first-seen order.
  std::vector<ComparisonRow> rows;
};

/// At least two runs; throws std::invalid_argument otherwise.
RunComparison compareRuns(const std::vector<ComparedRun>& runs);

/// v - v1, and (v - v1) / |v1| (nothing when v1 = 0 or a value is missing).
std::optional<double> absoluteDifference(std::optional<double> v1, std::optional<double> v);
std::optional<double> relativeDifference(std::optional<double> v1, std::optional<double> v);

/// Rows: status, then `rows`. Columns: metric, each run's value, then for every run after the
/// first its difference and relative difference to the first.
/// Terminal: "run 1: LABEL (DIR)" lines, then a table aligned by display width, values %.6g,
/// differences %+.4g, relative ones %+.1f%%, missing ones "-".
std::string comparisonText(const RunComparison& comparison);
/// CSV: header metric,L1..Ln,"delta Li","rel Li" (i >= 2), numbers in their shortest exact
/// form, the relative difference as a fraction, missing ones empty (RFC 4180 quoting).
std::string comparisonCsv(const RunComparison& comparison);
/// Markdown: a pipe table with the terminal's number formats ("|" in a label escaped as \|).
std::string comparisonMarkdown(const RunComparison& comparison);

}  // namespace slungsim
