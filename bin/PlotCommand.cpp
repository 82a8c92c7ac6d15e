// slungsim plot RUN_DIR... -o FIG.png [--panels LIST] [--from T] [--to T]: time series of any
// telemetry channels of one or more runs, overlaid (small multiples beyond a few runs).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "engine/TelemetryReader.hpp"
#include "figures/GnuplotFigure.hpp"
#include "figures/PlotPanels.hpp"

namespace slungsim::cli {
namespace {

namespace fs = std::filesystem;

/// What RUN_DIR/summary.json says about the run: its legend label ("scenario / controller
/// [preset] (overrides)"; the folder name without a summary) and its abrupt stops. The summary
/// is read as the telemetry reader reads it: a plain file only (a FIFO is refused, not waited on).
struct RunInfo {
  std::string csv, label;
  std::vector<double> stop_times_s;
};

RunInfo infoFor(const fs::path& run_dir, const fs::path& csv) {
  RunInfo info{csv.string(), run_dir.filename().string(), {}};
  const fs::path summary = run_dir / "summary.json";
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(summary, ec))) return info;
  try {
    const nlohmann::json j =
        nlohmann::json::parse(readRegularFile(summary.string(), kMaxSummaryBytes));
    info.label = j.value("scenario", info.label);
    const std::string controller = j.value("controller", "");
    const std::string preset = j.value("controller_preset", "");
    if (!controller.empty()) info.label += " / " + controller;
    if (!preset.empty()) info.label += " [" + preset + "]";
    // Runs of one scenario and controller differ by their --set overrides: those tell them apart.
    if (j.contains("overrides") && j["overrides"].is_array() && !j["overrides"].empty()) {
      std::string sets;
      for (const auto& o : j["overrides"]) {
        sets += (sets.empty() ? "" : ", ") + (o.is_string() ? o.get<std::string>() : o.dump());
      }
      info.label += " (" + sets + ")";
    }
    if (j.contains("metrics") && j["metrics"].contains("abrupt_stops")) {
      for (const auto& stop : j["metrics"]["abrupt_stops"]) {
        if (stop.contains("stop_time_s") && stop["stop_time_s"].is_number()) {
          info.stop_times_s.push_back(stop["stop_time_s"].get<double>());
        }
      }
    }
    return info;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(summary.string() + " is not valid JSON: " + e.what());
  }
}

/// The labels with any that occur more than once told apart by the RUN_DIR as given.
std::vector<std::string> distinctLabels(const std::vector<std::string>& labels,
                                        const std::vector<std::string>& run_dirs) {
  std::vector<std::string> out = labels;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (std::count(labels.begin(), labels.end(), labels[i]) > 1) {
      out[i] += " (" + run_dirs[i] + ")";
    }
  }
  return out;
}

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// The time window from --from/--to: each finite, from < to; an absent side is unbounded.
void applyWindow(GnuplotFigure& figure, std::optional<double> from, std::optional<double> to) {
  if (!from && !to) return;
  for (const auto& [name, v] : {std::pair{"--from", from}, std::pair{"--to", to}}) {
    if (v && !std::isfinite(*v)) {
      throw std::invalid_argument(std::string(name) + " " + text(*v) +
                                  ": expected a finite time in seconds");
    }
  }
  if (from && to && !(*from < *to)) {
    throw std::invalid_argument("--from " + text(*from) + " --to " + text(*to) +
                                ": --from must be earlier than --to");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  figure.setTimeWindow(from.value_or(-kInf), to.value_or(kInf));
}

struct PlotArgs {
  std::vector<std::string> run_dirs, labels, panels;
  std::string output, title;
  std::optional<double> from, to;
};

int commandPlot(const PlotArgs& a) {
  if (!a.labels.empty() && a.labels.size() != a.run_dirs.size()) {
    std::cerr << "error: give one --label per RUN_DIR (" << a.run_dirs.size() << " folders, "
              << a.labels.size() << " labels)\n";
    return exit_code::kBadInput;
  }
  std::vector<RunInfo> runs;
  for (const std::string& arg : a.run_dirs) {
    const fs::path dir(arg);
    const fs::path csv = fs::is_directory(dir) ? dir / "telemetry.csv" : dir;
    if (!fs::exists(csv)) {
      std::cerr << "error: " << csv.string() << " does not exist (expected a folder written by "
                << "`slungsim run`)\n";
      return exit_code::kBadInput;
    }
    runs.push_back(infoFor(fs::is_directory(dir) ? dir : dir.parent_path(), csv));
  }
  std::vector<std::string> labels = a.labels;
  std::string common;
  if (labels.empty()) {
    for (const RunInfo& r : runs) labels.push_back(r.label);
    labels = withoutCommonPrefix(distinctLabels(labels, a.run_dirs), &common);
  }
  // Every file is read and checked (engine/TelemetryReader.hpp) before gnuplot runs.
  std::vector<TelemetryColumns> data;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunInfo& r = runs[i];
    data.push_back(TelemetryColumns::read(r.csv, featureColumns(TelemetryColumns::header(r.csv))));
    if (data.back().nonFiniteRows() > 0) {
      std::cerr << "note: " << a.run_dirs[i] << ": the run diverged: its last "
                << data.back().nonFiniteRows()
                << " rows (from t = " << data.back().nonFiniteFrom_s()
                << " s) hold NaN/Inf; plotted up to the last finite row\n";
    }
  }
  const std::vector<FigurePanel> panels =
      a.panels.empty() ? defaultPanels(data)
                       : selectPanels(a.panels, TelemetryColumns::header(runs.front().csv));
  GnuplotFigure figure(a.title.empty() ? common : a.title, panels);
  applyWindow(figure, a.from, a.to);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    figure.addRun(runs[i].csv, labels[i], runs[i].stop_times_s);
  }
  figure.write(a.output);  // invalid_argument -> exit 2, runtime_error (gnuplot) -> exit 1
  std::cerr << "wrote " << a.output << "\n";
  return exit_code::kOk;
}

std::string panelsHelp() {
  std::string help = "panels, comma-separated or repeated: telemetry column names or groups (";
  for (const PanelGroup& g : panelGroups()) {
    help += g.name + (&g == &panelGroups().back() ? "" : ", ");
  }
  return help +
         "; theta and u are aliases of pitch and thrust); default: z, x, pitch, alpha, thrust "
         "(the paper's z, x, theta, alpha, u), plus y and beta for 3-D motion and the wind "
         "components that are non-zero";
}

}  // namespace

void addPlotCommand(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* plot = app.add_subcommand(
      "plot", "draw telemetry channels against t for runs (gnuplot; .png, .svg or .pdf)");
  plot->add_option("run_dirs", args->run_dirs,
                   "folders written by `slungsim run` (or telemetry.csv files); overlaid, more "
                   "than 5 as small multiples")
      ->required();
  plot->add_option("-o,--output,--out", args->output, "figure file: .png, .svg or .pdf")
      ->required();
  plot->add_option("--panels", args->panels, panelsHelp())->delimiter(',');
  plot->add_option("--from", args->from, "start of the time window [s]");
  plot->add_option("--to", args->to, "end of the time window [s]");
  plot->add_option("--label", args->labels,
                   "legend text per RUN_DIR, in order (default: scenario / controller, without "
                   "the part every run shares)");
  plot->add_option("--title", args->title,
                   "figure title (default: the part of the labels every run shares)");
  commands.push_back({plot, [args] { return commandPlot(*args); }});
}

}  // namespace slungsim::cli
