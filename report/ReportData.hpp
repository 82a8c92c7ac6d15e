#pragma once
// What a report page shows, gathered from a folder into one JSON value that the page's script
// (report/web/report.js) reads: for a run folder its summary.json (metrics, warnings,
// provenance), scenario.yaml (the resolved scenario, with its SHA-256 checked against the
// summary's), every finite row of telemetry.csv by column (name, unit, group and meaning from
// engine/TelemetrySchema.hpp; numbers as the shortest text that reads back to the same double)
// and the flight video if the folder has one; for a sweep folder its experiment, results table,
// the plot-sweep aggregates (figures/SweepAggregate.hpp: mean and min-max of each metric per
// swept value, per hue) and a link to each run.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace slungsim {

/// A folder that cannot be reported: missing, not a run or sweep folder, a missing or bad file.
/// The message names the file (telemetry errors: file:line:col).
class ReportInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// How the page refers to the run's MP4, if the folder has one.
enum class ReportVideo { Link, Embed, None };

/// DIR holds experiment.json and results.csv (written by `slungsim sweep` or `sweep merge`).
bool isSweepFolder(const std::string& dir);

/// The data of a run folder's page. `page_dir` is where the page will be: links (the video) are
/// relative to it. Throws ReportInputError naming the file, TelemetryFileError (file:line:col).
nlohmann::ordered_json runReportData(const std::string& run_dir, const std::string& page_dir,
                                     ReportVideo video);

/// The data of a sweep folder's page; each run links to its report.html when it has one, else to
/// its summary.json. Throws ReportInputError / ScenarioError naming the file.
nlohmann::ordered_json sweepReportData(const std::string& sweep_dir, const std::string& page_dir);

/// The whole of `path`; throws ReportInputError naming it (and `what` it is) if it is missing
/// or unreadable.
std::string readReportInput(const std::string& path, const std::string& what);
/// Throws ReportInputError naming `path` (and `what` it is) unless it is a regular file.
void requireReportInput(const std::string& path, const std::string& what);

/// `target` relative to `page_dir`, with '/' separators (a link the page can follow).
std::string relativeLink(const std::string& target, const std::string& page_dir);

}  // namespace slungsim
