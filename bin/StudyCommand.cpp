// slungsim study drag: the drag-effect study (studies/DragStudy.hpp).

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "studies/DragStudy.hpp"

namespace slungsim::cli {
namespace {

int commandStudyDrag(DragStudyOptions options) {
  options.stop_requested = &stopRequested();
  const std::string scenario =
      options.scenario_path.empty() ? DragStudy::defaultScenarioPath() : options.scenario_path;
  std::cerr << "drag study: " << scenario << " | " << options.cd_area_m2.size() << " C_d*A x "
            << options.wind_speeds_m_s.size() << " wind speeds x " << options.gains_m_s_rad.size()
            << " gains, 2 excitations each, " << options.threads << " threads\n";
  const DragStudyResult result = DragStudy::run(options);
  std::cout << result.markdown;
  int diverged = 0;
  for (const DragStudyCase& c : result.cases) diverged += c.status == RunStatus::Diverged ? 1 : 0;
  std::cerr << "wrote " << options.out_dir << "/drag_study.csv and " << options.out_dir
            << "/drag_study.md (" << result.cases.size() << " cases";
  if (diverged > 0) std::cerr << ", " << diverged << " diverged";
  std::cerr << ")\n";
  if (result.interrupted) return exit_code::kInterrupted;
  if (diverged > 0) return exit_code::kDiverged;
  return exit_code::kOk;
}

}  // namespace

void addStudyCommand(CLI::App& app, CommandList& commands) {
  CLI::App* study = app.add_subcommand("study", "parameter studies over many runs");
  study->require_subcommand(1);
  auto options = std::make_shared<DragStudyOptions>();
  options->out_dir = "out";
  CLI::App* drag = study->add_subcommand(
      "drag", "swing decay rate vs payload C_d*A, wind speed and alpha-feedback gain");
  drag->add_option("--set", options->overrides,
                   "override a key of the base scenario: key.path=value (repeatable)");
  drag->add_option("--out", options->out_dir, "output folder for drag_study.csv/.md")
      ->capture_default_str();
  drag->add_option("--scenario", options->scenario_path,
                   "base scenario file or shipped world (default: drag-study)");
  drag->add_option("--cda", options->cd_area_m2, "payload C_d*A values [m^2], comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  drag->add_option("--wind", options->wind_speeds_m_s, "mean wind speeds [m/s], comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  drag->add_option("--gains", options->gains_m_s_rad,
                   "alpha-feedback gains k_alpha [m/(s rad)], comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  drag->add_option("--threads", options->threads, "worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  commands.push_back({drag, [options] { return commandStudyDrag(*options); }});
}

}  // namespace slungsim::cli
