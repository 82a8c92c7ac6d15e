#pragma once
// What a sweep figure shows, computed from a results table (`slungsim sweep`'s results.csv):
// a metric over the rows that share a swept value (the seeds or replicates of a grid point),
// as mean, min and max. Rows whose status is not `completed` or whose metric cell is empty
// (null: e.g. never settled) are left out and counted. A column whose values are all numbers
// is ordered numerically; otherwise its values are sorted as text with the numbers inside
// compared as numbers ("[4, 0, 0]" before "[12, 0, 0]").

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "figures/ResultsTable.hpp"

namespace slungsim {

/// What to plot: column names of the results table.
struct SweepPlotSpec {
  std::string x_key;         ///< the swept key along x (--x)
  std::string y_metric;      ///< the metric plotted (--y); must be numeric
  std::string hue_key;       ///< one line per value of this key (--hue); empty: one line
  std::string heatmap_key;   ///< a heat map over x and this key (--heatmap); empty: lines
  bool force_log_x = false;  ///< --logx: log x axis (every x must then be > 0)
};

struct SweepStats {
  double mean = 0.0, min = 0.0, max = 0.0;
  int count = 0;  ///< rows behind the numbers
};

/// The rows left out, and why.
struct SweepSkips {
  int not_completed = 0;                ///< status other than `completed`
  std::map<std::string, int> statuses;  ///< those, by status
  int no_value = 0;                     ///< completed, metric cell empty
  int total() const { return not_completed + no_value; }
  /// "3 runs left out: 2 not completed (diverged 2), 1 without a value of M"; empty if none.
  std::string note(const std::string& metric) const;
};

/// The distinct values of a column over the rows used, in plotting order.
struct SweepAxis {
  bool numeric = false;
  std::vector<std::string> labels;  ///< cell text of each value
  std::vector<double> values;       ///< numeric: the values; else 0, 1, 2, ... (positions)
};

struct SweepSeries {
  std::string hue_label;  ///< cell text of the hue value; empty without --hue
  /// One entry per x value (index into SweepLines::x); nothing where no row has that pair.
  std::vector<std::optional<SweepStats>> points;
};

struct SweepLines {
  SweepAxis x;
  bool log_x = false;
  std::vector<SweepSeries> series;  ///< one per hue value (one without --hue)
  SweepSkips skipped;
  int rows_used = 0;
};

struct SweepGrid {
  SweepAxis x, y;                                ///< y: the --heatmap key
  std::vector<std::optional<SweepStats>> cells;  ///< cells[iy * x.labels.size() + ix]
  SweepSkips skipped;
  int rows_used = 0;
  const std::optional<SweepStats>& at(std::size_t ix, std::size_t iy) const {
    return cells[iy * x.labels.size() + ix];
  }
};

/// Mean and min-max of spec.y_metric per (hue, x). Throws std::invalid_argument for an unknown
/// column (naming the option, listing the columns, suggesting the closest), a y column with a
/// non-numeric cell (naming file:line and the value), an empty table, no usable row, or
/// --logx with an x value <= 0 or not a number.
SweepLines aggregateLines(const ResultsTable& table, const SweepPlotSpec& spec);

/// Mean (and min-max) of spec.y_metric per (x, heatmap key); same errors.
SweepGrid aggregateGrid(const ResultsTable& table, const SweepPlotSpec& spec);

}  // namespace slungsim
