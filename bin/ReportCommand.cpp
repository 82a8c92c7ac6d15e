// slungsim report RUN_DIR|SWEEP_DIR [-o PAGE.html]: one self-contained HTML page of a run (plots,
// 3-D replay, metrics, scenario, provenance, video) or of a sweep (results table, plot-sweep
// views, links to the runs). report/ does the work.

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "engine/TelemetryReader.hpp"
#include "report/Report.hpp"

namespace slungsim::cli {
namespace {

struct ReportArgs {
  ReportRequest request;
  std::string video = "link";
};

int commandReport(ReportArgs& args) {
  args.request.video = args.video == "embed"  ? ReportVideo::Embed
                       : args.video == "none" ? ReportVideo::None
                                              : ReportVideo::Link;
  const auto start = std::chrono::steady_clock::now();
  ReportWritten written;
  try {
    const ReportAssets assets = loadReportAssets();  // ReportAssetError: setup, exit 1
    written = writeReport(args.request, assets);
  } catch (const std::invalid_argument& e) {  // ReportInputError, TelemetryFileError, CSV errors
    std::cerr << "error: " << e.what() << "\n";
    return exit_code::kBadInput;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (written.run_reports > 0) {
    std::cerr << "wrote " << written.run_reports << " run pages (runs/ID/report.html)\n";
  }
  std::cerr << "wrote " << written.path << " (" << written.kind << ", " << written.rows
            << (written.kind == "run" ? " telemetry rows, " : " runs, ") << written.bytes
            << " bytes, " << seconds << " s)\n";
  return exit_code::kOk;
}

}  // namespace

void addReportCommand(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "write one self-contained HTML page of a run (plots, 3-D replay, metrics, scenario, "
      "provenance) or of a sweep (results table, plot-sweep views); opens offline");
  cmd->add_option("dir", args->request.input_dir, "run folder or sweep folder")->required();
  cmd->add_option("-o,--output", args->request.output_path, "the page (default: DIR/report.html)");
  cmd->add_option("--video", args->video,
                  "the run folder's MP4: link (a relative link), embed (base64 in the page) or "
                  "none")
      ->check(CLI::IsMember({"link", "embed", "none"}))
      ->default_str("link");
  cmd->add_flag("--runs", args->request.run_reports,
                "a sweep: also write runs/ID/report.html for each run with telemetry, linked from "
                "the table");
  commands.push_back({cmd, [args] { return commandReport(*args); }});
}

}  // namespace slungsim::cli
