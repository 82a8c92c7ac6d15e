#pragma once
// `slungsim report DIR -o PAGE.html`: one self-contained HTML page from a run or sweep folder,
// readable offline (every library, style and datum inline; a video linked or embedded). Input
// errors throw before anything is written; the page is written to a temporary and renamed, so
// PAGE.html is complete or untouched (engine/OutputFiles.hpp).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "report/ReportAssets.hpp"
#include "report/ReportData.hpp"

namespace slungsim {

struct ReportRequest {
  std::string input_dir;    ///< a run folder (summary.json, telemetry.csv) or a sweep folder
  std::string output_path;  ///< the page; empty: INPUT_DIR/report.html
  ReportVideo video = ReportVideo::Link;
  bool run_reports = false;  ///< a sweep: also write runs/ID/report.html for runs with telemetry
};

struct ReportWritten {
  std::string kind;  ///< "run" or "sweep"
  std::string path;
  std::uintmax_t bytes = 0;
  std::size_t rows = 0;  ///< telemetry rows (run) or results rows (sweep)
  int run_reports = 0;   ///< sweep with run_reports: pages written for its runs
};

/// Throws ReportInputError / TelemetryFileError / ScenarioError (bad input: exit 2),
/// ReportAssetError or std::runtime_error (setup or I/O: exit 1).
ReportWritten writeReport(const ReportRequest& request, const ReportAssets& assets);

/// The page: `assets`' template with its slots filled, `data` as the page's JSON.
std::string reportPage(const ReportAssets& assets, const nlohmann::ordered_json& data,
                       const std::string& title);

}  // namespace slungsim
