#include <filesystem>
#include <set>

#include "figures/ResultsTable.hpp"
#include "figures/SweepAggregate.hpp"
#include "report/ReportData.hpp"
#include "studies/SweepResults.hpp"

namespace slungsim {
namespace fs = std::filesystem;
namespace {

/// The results table's columns that are metrics: after the run's bookkeeping and swept values,
/// and numeric in every non-empty cell (what plot-sweep accepts as --y).
std::vector<std::string> metricColumns(const ResultsTable& table, const SweepManifest& manifest) {
  const std::set<std::string> not_metrics(manifest.swept_keys.begin(), manifest.swept_keys.end());
  static const std::set<std::string> bookkeeping = {"id", "index", "seed", "status"};
  std::vector<std::string> metrics;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const std::string& name = table.header[c];
    if (not_metrics.count(name) || bookkeeping.count(name)) continue;
    bool numeric = true, any = false;
    for (const std::vector<std::string>& row : table.rows) {
      if (row[c].empty()) continue;
      any = true;
      numeric = numeric && parseNumber(row[c]).has_value();
    }
    if (numeric && any) metrics.push_back(name);
  }
  return metrics;
}

nlohmann::ordered_json statsArray(const std::vector<std::optional<SweepStats>>& points,
                                  double SweepStats::*field) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const std::optional<SweepStats>& p : points) {
    a.push_back(p ? nlohmann::ordered_json((*p).*field) : nlohmann::ordered_json(nullptr));
  }
  return a;
}

/// One plot-sweep view (lines): metric `y` against swept key `x`, one line per `hue` value.
nlohmann::ordered_json lineView(const ResultsTable& table, const SweepPlotSpec& spec) {
  const SweepLines lines = aggregateLines(table, spec);
  nlohmann::ordered_json v;
  v["x"] = spec.x_key;
  v["y"] = spec.y_metric;
  v["hue"] = spec.hue_key;
  v["numeric_x"] = lines.x.numeric;
  v["log_x"] = lines.log_x;
  v["x_labels"] = lines.x.labels;
  v["x_values"] = lines.x.values;
  v["rows_used"] = lines.rows_used;
  v["note"] = lines.skipped.note(spec.y_metric);
  nlohmann::ordered_json series = nlohmann::ordered_json::array();
  for (const SweepSeries& s : lines.series) {
    nlohmann::ordered_json one;
    one["hue"] = s.hue_label;
    one["mean"] = statsArray(s.points, &SweepStats::mean);
    one["min"] = statsArray(s.points, &SweepStats::min);
    one["max"] = statsArray(s.points, &SweepStats::max);
    series.push_back(std::move(one));
  }
  v["series"] = std::move(series);
  return v;
}

/// Every metric against every swept key, alone and with each other swept key as the hue. A
/// metric no row has a value of (e.g. never settled anywhere) gives no view.
nlohmann::ordered_json views(const ResultsTable& table, const SweepManifest& manifest) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const std::string& y : metricColumns(table, manifest)) {
    for (const std::string& x : manifest.swept_keys) {
      std::vector<std::string> hues = {""};
      for (const std::string& h : manifest.swept_keys) {
        if (h != x) hues.push_back(h);
      }
      for (const std::string& hue : hues) {
        SweepPlotSpec spec;
        spec.x_key = x;
        spec.y_metric = y;
        spec.hue_key = hue;
        try {
          out.push_back(lineView(table, spec));
        } catch (const std::invalid_argument&) {
          // no usable row for this metric (all empty or not completed): nothing to draw
        }
      }
    }
  }
  return out;
}

nlohmann::ordered_json runLinks(const ResultsTable& table, const std::string& sweep_dir,
                                const std::string& page_dir) {
  const std::size_t id_column = table.column("id", "the results table");
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const std::vector<std::string>& row : table.rows) {
    const fs::path run = fs::path(sweep_dir) / "runs" / row[id_column];
    std::error_code ec;
    const bool has_report = fs::is_regular_file(run / "report.html", ec);
    nlohmann::ordered_json r;
    r["id"] = row[id_column];
    r["has_report"] = has_report;
    r["link"] =
        relativeLink((run / (has_report ? "report.html" : "summary.json")).string(), page_dir);
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace

nlohmann::ordered_json sweepReportData(const std::string& sweep_dir, const std::string& page_dir) {
  const fs::path dir(sweep_dir);
  const SweepManifest manifest = readManifest((dir / "experiment.json").string());
  const std::string results_path = (dir / "results.csv").string();
  const ResultsTable table = ResultsTable::fromText(
      readReportInput(results_path, "the sweep's results table"), results_path);
  nlohmann::ordered_json data;
  data["kind"] = "sweep";
  nlohmann::ordered_json experiment;
  experiment["name"] = manifest.name;
  experiment["source"] = manifest.source;
  experiment["base"] = manifest.base;
  experiment["hash"] = manifest.hash;
  experiment["swept_keys"] = manifest.swept_keys;
  experiment["runs"] = manifest.runs.size();
  data["experiment"] = std::move(experiment);
  data["results"] = {{"file", "results.csv"}, {"header", table.header}, {"rows", table.rows}};
  data["runs"] = runLinks(table, sweep_dir, page_dir);
  data["views"] = views(table, manifest);
  return data;
}

}  // namespace slungsim
