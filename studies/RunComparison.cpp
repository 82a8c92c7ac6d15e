#include "studies/RunComparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "engine/Telemetry.hpp"
#include "engine/TelemetryReader.hpp"
#include "studies/SweepResults.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const Json& requireKey(const Json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key)) throw ScenarioError(file, key, "missing (not a run's summary.json)");
  return j.at(key);
}

std::string requireText(const Json& j, const std::string& key, const std::string& file) {
  const Json& v = requireKey(j, key, file);
  if (!v.is_string()) throw ScenarioError(file, key, "expected a string, got " + v.dump());
  return v.get<std::string>();
}

std::vector<std::string> overridesOf(const Json& j, const std::string& file) {
  std::vector<std::string> out;
  if (!j.contains("overrides")) return out;
  const Json& list = j.at("overrides");
  if (!list.is_array())
    throw ScenarioError(file, "overrides", "expected a list, got " + list.dump());
  for (const Json& o : list) {
    if (!o.is_string()) {
      throw ScenarioError(file, "overrides", "expected a list of strings, got " + o.dump());
    }
    out.push_back(o.get<std::string>());
  }
  return out;
}

std::string folderName(const std::string& dir) {
  fs::path p(dir);
  if (p.filename().empty()) p = p.parent_path();  // "out/a/" -> "a"
  return p.filename().string();
}

std::string printed(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

/// The cells of one table row as text: metric, values, then (difference, relative) per run
/// after the first. `number(kind, v)` formats kind 0 = value, 1 = difference, 2 = relative.
template <class Format>
std::vector<std::string> rowCells(const ComparisonRow& row, Format number) {
  std::vector<std::string> cells = {row.metric};
  for (const auto& v : row.values) cells.push_back(number(0, v));
  for (std::size_t i = 1; i < row.values.size(); ++i) {
    cells.push_back(number(1, absoluteDifference(row.values[0], row.values[i])));
    cells.push_back(number(2, relativeDifference(row.values[0], row.values[i])));
  }
  return cells;
}

/// The status row: each run's status, no differences ("same"/"differs" would be noise).
std::vector<std::string> statusCells(const RunComparison& c, const std::string& none) {
  std::vector<std::string> cells = {"status"};
  for (const std::string& s : c.statuses) cells.push_back(s);
  for (std::size_t i = 1; i < c.statuses.size(); ++i) {
    cells.push_back(none);
    cells.push_back(none);
  }
  return cells;
}

std::vector<std::string> headerCells(const RunComparison& c, const std::string& delta,
                                     const std::string& rel) {
  std::vector<std::string> cells = {"metric"};
  for (const std::string& l : c.labels) cells.push_back(l);
  for (std::size_t i = 1; i < c.labels.size(); ++i) {
    cells.push_back(delta + c.labels[i]);
    cells.push_back(rel + c.labels[i]);
  }
  return cells;
}

/// The terminal's and Markdown's number formats.
std::string readable(int kind, const std::optional<double>& v) {
  if (!v) return "-";
  if (kind == 0) return printed("%.6g", *v);
  if (kind == 1) return printed("%+.4g", *v);
  return printed("%+.1f%%", 100.0 * *v);
}

/// Columns on a terminal: code points, not bytes (labels and headers may hold α, Δ).
std::size_t displayWidth(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

ComparedRun readComparedRun(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) throw ScenarioError(run_dir, "", "no such run folder");
  const std::string file = (fs::path(run_dir) / "summary.json").string();
  if (!fs::exists(file)) {
    const bool sweep = fs::exists(fs::path(run_dir) / "experiment.json");
    throw ScenarioError(file, "",
                        sweep ? "no such file: this is a sweep folder; compare its runs, "
                                "DIR/runs/ID"
                              : "no such file (not a run folder)");
  }
  const std::string text = readRegularFile(file, kMaxSummaryBytes);
  ComparedRun run;
  for (SummaryNumber& n : summaryNumbers(text, file)) {  // parses and checks every number
    run.columns.push_back(std::move(n.column));
    run.values.push_back(n.value);
  }
  const Json j = Json::parse(text);
  run.identity = {run_dir, requireText(j, "scenario", file), overridesOf(j, file)};
  run.status = requireText(j, "status", file);
  const Json& t = requireKey(j, "simulated_time_s", file);
  if (!t.is_number()) throw ScenarioError(file, "simulated_time_s", "expected a number");
  run.simulated_time_s = t.get<double>();
  return run;
}

std::vector<std::string> runLabels(const std::vector<RunIdentity>& runs) {
  std::map<std::string, std::size_t> override_count;
  std::set<std::string> scenarios;
  for (const RunIdentity& r : runs) {
    scenarios.insert(r.scenario);
    for (const std::string& o : std::set<std::string>(r.overrides.begin(), r.overrides.end())) {
      ++override_count[o];
    }
  }
  std::vector<std::string> labels;
  for (const RunIdentity& r : runs) {
    std::string label = scenarios.size() > 1 ? r.scenario : "";
    for (const std::string& o : r.overrides) {
      if (override_count[o] == runs.size()) continue;  // shared by all: says nothing
      label += (label.empty() ? "" : ", ") + o;
    }
    labels.push_back(label.empty() ? folderName(r.dir) : label);
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (std::count(labels.begin(), labels.end(), labels[i]) < 2) continue;
    const std::string same = labels[i];
    for (std::size_t k = 0; k < labels.size(); ++k) {
      if (labels[k] == same) labels[k] += " [" + folderName(runs[k].dir) + "]";
    }
  }
  return labels;
}

RunComparison compareRuns(const std::vector<ComparedRun>& runs) {
  if (runs.size() < 2) {
    throw std::invalid_argument("compare: give at least two run folders, got " +
                                std::to_string(runs.size()));
  }
  RunComparison c;
  std::vector<RunIdentity> ids;
  for (const ComparedRun& r : runs) {
    ids.push_back(r.identity);
    c.dirs.push_back(r.identity.dir);
    c.statuses.push_back(r.status);
  }
  c.labels = runLabels(ids);
  ComparisonRow time{"simulated_time_s", {}};
  for (const ComparedRun& r : runs) time.values.push_back(r.simulated_time_s);
  c.rows.push_back(time);
  std::map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t k = 0; k < runs[i].columns.size(); ++k) {
      const std::string& column = runs[i].columns[k];
      auto [it, fresh] = row_of.emplace(column, c.rows.size());
      if (fresh) c.rows.push_back({column, std::vector<std::optional<double>>(runs.size())});
      c.rows[it->second].values[i] = runs[i].values[k];
    }
  }
  return c;
}

std::optional<double> absoluteDifference(std::optional<double> v1, std::optional<double> v) {
  if (!v1 || !v) return std::nullopt;
  return *v - *v1;
}

std::optional<double> relativeDifference(std::optional<double> v1, std::optional<double> v) {
  if (!v1 || !v || *v1 == 0.0) return std::nullopt;
  return (*v - *v1) / std::abs(*v1);
}

std::string comparisonText(const RunComparison& c) {
  std::string out;
  for (std::size_t i = 0; i < c.labels.size(); ++i) {
    out += "run " + std::to_string(i + 1) + ": " + c.labels[i] + " (" + c.dirs[i] + ")\n";
  }
  std::vector<std::vector<std::string>> table = {headerCells(c, "Δ ", "Δ% "), statusCells(c, "")};
  for (const ComparisonRow& row : c.rows) table.push_back(rowCells(row, readable));
  std::vector<std::size_t> width(table.front().size(), 0);
  for (const auto& cells : table) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      width[k] = std::max(width[k], displayWidth(cells[k]));
    }
  }
  for (std::size_t r = 0; r < table.size(); ++r) {
    std::string line;
    for (std::size_t k = 0; k < table[r].size(); ++k) {
      const std::string pad(width[k] - displayWidth(table[r][k]), ' ');
      line += (k == 0 ? "" : "  ") + (k == 0 ? table[r][k] + pad : pad + table[r][k]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
    if (r == 0) {
      std::size_t total = 0;
      for (std::size_t w : width) total += w;
      out += std::string(total + 2 * (width.size() - 1), '-') + "\n";
    }
  }
  return out;
}

std::string comparisonCsv(const RunComparison& c) {
  auto exact = [](int, const std::optional<double>& v) {
    return v ? formatNumber(*v) : std::string();
  };
  std::vector<std::vector<std::string>> table = {headerCells(c, "delta ", "rel "),
                                                 statusCells(c, "")};
  for (const ComparisonRow& row : c.rows) table.push_back(rowCells(row, exact));
  std::string out;
  for (const auto& cells : table) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k > 0) out += ',';  // (`out += "," + text` trips GCC 12's false -Wrestrict)
      out += csvField(cells[k]);
    }
    out += "\n";
  }
  return out;
}

std::string comparisonMarkdown(const RunComparison& c) {
  auto escaped = [](const std::string& s) {
    std::string out;
    for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  std::vector<std::vector<std::string>> table = {headerCells(c, "Δ ", "Δ% "), statusCells(c, "")};
  for (const ComparisonRow& row : c.rows) table.push_back(rowCells(row, readable));
  std::string out;
  for (std::size_t r = 0; r < table.size(); ++r) {
    out += "|";
    for (const std::string& cell : table[r]) {
      out += ' ';
      out += escaped(cell);
      out += " |";
    }
    out += "\n";
    if (r == 0) {
      out += "|---|";
      for (std::size_t k = 1; k < table[r].size(); ++k) out += "---:|";
      out += "\n";
    }
  }
  return out;
}

}  // namespace slungsim
