// slungsim plot RUN_DIR... -o FIG.png: the paper-style panels of one or more runs, overlaid.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "figures/GnuplotFigure.hpp"

namespace slungsim::cli {
namespace {

namespace fs = std::filesystem;

/// "scenario / controller [preset]" from RUN_DIR/summary.json; the folder name without one.
std::string labelFor(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return run_dir.filename().string();
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    std::string label = j.value("scenario", run_dir.filename().string());
    const std::string controller = j.value("controller", "");
    const std::string preset = j.value("controller_preset", "");
    if (!controller.empty()) label += " / " + controller;
    if (!preset.empty()) label += " [" + preset + "]";
    return label;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument((run_dir / "summary.json").string() +
                                " is not valid JSON: " + e.what());
  }
}

int commandPlot(const std::vector<std::string>& run_dirs, const std::vector<std::string>& labels,
                const std::string& output, const std::string& title) {
  if (!labels.empty() && labels.size() != run_dirs.size()) {
    std::cerr << "error: give one --label per RUN_DIR (" << run_dirs.size() << " folders, "
              << labels.size() << " labels)\n";
    return exit_code::kBadInput;
  }
  GnuplotFigure figure(title);
  for (std::size_t i = 0; i < run_dirs.size(); ++i) {
    const fs::path dir(run_dirs[i]);
    const fs::path csv = fs::is_directory(dir) ? dir / "telemetry.csv" : dir;
    if (!fs::exists(csv)) {
      std::cerr << "error: " << csv.string() << " does not exist (expected a folder written by "
                << "`slungsim run`)\n";
      return exit_code::kBadInput;
    }
    const fs::path run_dir = fs::is_directory(dir) ? dir : dir.parent_path();
    figure.addRun(csv.string(), labels.empty() ? labelFor(run_dir) : labels[i]);
  }
  figure.write(output);  // invalid_argument -> exit 2, runtime_error (gnuplot) -> exit 1
  std::cerr << "wrote " << output << "\n";
  return exit_code::kOk;
}

}  // namespace

void addPlotCommand(CLI::App& app, CommandList& commands) {
  struct Args {
    std::vector<std::string> run_dirs, labels;
    std::string output, title;
  };
  auto args = std::make_shared<Args>();
  CLI::App* plot = app.add_subcommand(
      "plot", "draw z, x, theta, alpha, u against t for runs (gnuplot; .png, .svg or .pdf)");
  plot->add_option("run_dirs", args->run_dirs,
                   "folders written by `slungsim run` (or telemetry.csv files); overlaid")
      ->required();
  plot->add_option("-o,--output", args->output, "figure file: .png, .svg or .pdf")->required();
  plot->add_option("--label", args->labels,
                   "legend text per RUN_DIR, in order (default: scenario / controller)");
  plot->add_option("--title", args->title, "figure title");
  commands.push_back({plot, [args] {
                        return commandPlot(args->run_dirs, args->labels, args->output, args->title);
                      }});
}

}  // namespace slungsim::cli
