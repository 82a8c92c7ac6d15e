#include "figures/SweepAggregate.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "engine/RunResult.hpp"

namespace slungsim {
namespace {

/// The rows that count (completed, metric present) and their metric values.
struct UsableRows {
  std::vector<std::size_t> rows;
  std::vector<double> y;
  SweepSkips skipped;
};

UsableRows usableRows(const ResultsTable& t, const std::string& metric) {
  const std::size_t y_col = t.column(metric, "--y");
  if (t.rows.empty()) {
    throw std::invalid_argument("results table " + t.source +
                                " has no rows, only a header (did the sweep run?)");
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r) {  // the column must be numeric throughout
    const std::string& cell = t.rows[r][y_col];
    if (!cell.empty() && !parseNumber(cell)) {
      throw std::invalid_argument(t.source + ":" + std::to_string(t.row_lines[r]) + ": --y '" +
                                  metric + "' must be a numeric column, got '" + cell + "'");
    }
  }
  const std::optional<std::size_t> status_col = t.find("status");
  UsableRows u;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (status_col && t.rows[r][*status_col] != toString(RunStatus::Completed)) {
      ++u.skipped.not_completed;
      ++u.skipped.statuses[t.rows[r][*status_col]];
      continue;
    }
    const std::optional<double> y = parseNumber(t.rows[r][y_col]);
    if (!y) {
      ++u.skipped.no_value;
      continue;
    }
    u.rows.push_back(r);
    u.y.push_back(*y);
  }
  if (u.rows.empty()) {
    throw std::invalid_argument("no run in " + t.source + " has a value of '" + metric +
                                "' to plot: " + u.skipped.note(metric));
  }
  return u;
}

/// Text order with the numbers inside compared as numbers: "[4, 0, 0]" before "[12, 0, 0]".
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  auto startsNumber = [](const std::string& s, std::size_t k) {
    return std::isdigit(static_cast<unsigned char>(s[k])) ||
           (s[k] == '-' && k + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[k + 1])));
  };
  while (i < a.size() && j < b.size()) {
    if (startsNumber(a, i) && startsNumber(b, j)) {
      char *end_a = nullptr, *end_b = nullptr;
      const double x = std::strtod(a.c_str() + i, &end_a);
      const double y = std::strtod(b.c_str() + j, &end_b);
      if (x != y) return x < y;
      i = static_cast<std::size_t>(end_a - a.c_str());
      j = static_cast<std::size_t>(end_b - b.c_str());
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

/// The distinct values of column `col` over `rows`, and the axis position of each row.
SweepAxis makeAxis(const ResultsTable& t, std::size_t col, const std::vector<std::size_t>& rows,
                   std::vector<std::size_t>& position_of_row) {
  SweepAxis axis;
  axis.numeric = std::all_of(rows.begin(), rows.end(), [&](std::size_t r) {
    return parseNumber(t.rows[r][col]).has_value();
  });
  position_of_row.clear();
  if (axis.numeric) {
    std::map<double, std::string> distinct;  // value -> text it first appeared as
    for (std::size_t r : rows) distinct.emplace(*parseNumber(t.rows[r][col]), t.rows[r][col]);
    for (const auto& [value, text] : distinct) {
      axis.values.push_back(value);
      axis.labels.push_back(text);
    }
    for (std::size_t r : rows) {
      const double v = *parseNumber(t.rows[r][col]);
      position_of_row.push_back(static_cast<std::size_t>(
          std::lower_bound(axis.values.begin(), axis.values.end(), v) - axis.values.begin()));
    }
    return axis;
  }
  for (std::size_t r : rows) {
    const std::string& text = t.rows[r][col];
    if (std::find(axis.labels.begin(), axis.labels.end(), text) == axis.labels.end()) {
      axis.labels.push_back(text);
    }
  }
  std::sort(axis.labels.begin(), axis.labels.end(), naturalLess);
  for (std::size_t i = 0; i < axis.labels.size(); ++i) axis.values.push_back(double(i));
  for (std::size_t r : rows) {
    const auto it = std::find(axis.labels.begin(), axis.labels.end(), t.rows[r][col]);
    position_of_row.push_back(static_cast<std::size_t>(it - axis.labels.begin()));
  }
  return axis;
}

void accumulate(std::optional<SweepStats>& s, double y) {
  if (!s) {
    s = SweepStats{y, y, y, 1};
    return;
  }
  s->mean += y;  // a sum until finish()
  s->min = std::min(s->min, y);
  s->max = std::max(s->max, y);
  ++s->count;
}

void finish(std::vector<std::optional<SweepStats>>& cells) {
  for (std::optional<SweepStats>& s : cells) {
    if (s) s->mean /= s->count;
  }
}

bool wantsLogX(const SweepAxis& x, bool forced, const std::string& key) {
  const bool positive =
      x.numeric && std::all_of(x.values.begin(), x.values.end(), [](double v) { return v > 0.0; });
  if (forced && !positive) {
    throw std::invalid_argument("--logx: every value of '" + key +
                                "' must be a number > 0 for a log axis");
  }
  if (forced) return true;
  return positive && x.values.back() > 100.0 * x.values.front();  // spans more than 2 decades
}

}  // namespace

std::string SweepSkips::note(const std::string& metric) const {
  if (total() == 0) return "";
  std::ostringstream s;
  s << total() << (total() == 1 ? " run" : " runs") << " left out:";
  if (not_completed > 0) {
    s << " " << not_completed << " not completed (";
    const char* separator = "";
    for (const auto& [status, n] : statuses) {
      s << separator << (status.empty() ? "no status" : status) << " " << n;
      separator = ", ";
    }
    s << ")";
  }
  if (no_value > 0) {
    s << (not_completed > 0 ? "," : "") << " " << no_value << " without a value of " << metric;
  }
  return s.str();
}

SweepLines aggregateLines(const ResultsTable& table, const SweepPlotSpec& spec) {
  const std::size_t x_col = table.column(spec.x_key, "--x");
  const std::optional<std::size_t> hue_col =
      spec.hue_key.empty() ? std::nullopt : std::optional(table.column(spec.hue_key, "--hue"));
  const UsableRows u = usableRows(table, spec.y_metric);
  SweepLines lines;
  std::vector<std::size_t> x_pos, hue_pos;
  lines.x = makeAxis(table, x_col, u.rows, x_pos);
  lines.log_x = wantsLogX(lines.x, spec.force_log_x, spec.x_key);
  SweepAxis hue;
  if (hue_col) {
    hue = makeAxis(table, *hue_col, u.rows, hue_pos);
  } else {
    hue.labels = {""};
    hue_pos.assign(u.rows.size(), 0);
  }
  for (const std::string& label : hue.labels) {
    lines.series.push_back({label, std::vector<std::optional<SweepStats>>(lines.x.labels.size())});
  }
  for (std::size_t i = 0; i < u.rows.size(); ++i) {
    accumulate(lines.series[hue_pos[i]].points[x_pos[i]], u.y[i]);
  }
  for (SweepSeries& s : lines.series) finish(s.points);
  lines.skipped = u.skipped;
  lines.rows_used = static_cast<int>(u.rows.size());
  return lines;
}

SweepGrid aggregateGrid(const ResultsTable& table, const SweepPlotSpec& spec) {
  const std::size_t x_col = table.column(spec.x_key, "--x");
  const std::size_t y_col = table.column(spec.heatmap_key, "--heatmap");
  const UsableRows u = usableRows(table, spec.y_metric);
  // The axes span every row, used or not, so a point whose runs all lack the metric (never
  // settled, diverged) shows as an empty cell instead of vanishing from the map.
  std::vector<std::size_t> all(table.rows.size()), x_pos, y_pos;
  for (std::size_t r = 0; r < all.size(); ++r) all[r] = r;
  SweepGrid grid;
  grid.x = makeAxis(table, x_col, all, x_pos);
  grid.y = makeAxis(table, y_col, all, y_pos);
  grid.cells.resize(grid.x.labels.size() * grid.y.labels.size());
  for (std::size_t i = 0; i < u.rows.size(); ++i) {
    const std::size_t r = u.rows[i];
    accumulate(grid.cells[y_pos[r] * grid.x.labels.size() + x_pos[r]], u.y[i]);
  }
  finish(grid.cells);
  grid.skipped = u.skipped;
  grid.rows_used = static_cast<int>(u.rows.size());
  return grid;
}

}  // namespace slungsim
