// slungsim plot-sweep results.csv --x KEY --y METRIC [--hue KEY | --heatmap KEY] -o FIG.png:
// a metric of a sweep against a swept key (figures/SweepFigure does the work).

#include <CLI/CLI.hpp>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "figures/ResultsTable.hpp"
#include "figures/SweepFigure.hpp"

namespace slungsim::cli {
namespace {

struct PlotSweepArgs {
  std::string results, output, title;
  SweepPlotSpec spec;
};

int commandPlotSweep(const PlotSweepArgs& args) {
  const ResultsTable table = ResultsTable::read(args.results);  // invalid_argument -> exit 2
  SweepFigure figure(table, args.spec);
  if (!args.title.empty()) figure.setTitle(args.title);
  figure.write(args.output);  // gnuplot failures -> runtime_error -> exit 1
  if (const std::string note = figure.note(); !note.empty()) std::cerr << "note: " << note << "\n";
  std::cerr << "wrote " << args.output << "\n";
  return exit_code::kOk;
}

}  // namespace

void addPlotSweepCommand(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<PlotSweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot-sweep",
      "draw a metric of a sweep against a swept key: mean and min-max band over seeds, one line "
      "per --hue value, or a heat map over two keys (gnuplot; .png, .svg or .pdf)");
  cmd->add_option("results", args->results, "results.csv written by `slungsim sweep`")->required();
  cmd->add_option("--x", args->spec.x_key, "column along x, e.g. payload.rod_length_m")->required();
  cmd->add_option("--y", args->spec.y_metric, "numeric column plotted, e.g. alpha_peak_rad")
      ->required();
  cmd->add_option("--hue", args->spec.hue_key, "one line per value of this column");
  cmd->add_option("--heatmap", args->spec.heatmap_key,
                  "a heat map of the mean over --x and this column instead of lines");
  cmd->add_flag("--logx", args->spec.force_log_x,
                "log x axis (default: when every x > 0 and they span more than 2 decades)");
  cmd->add_option("--title", args->title, "figure title (default: METRIC against KEY)");
  cmd->add_option("-o,--output,--out", args->output, "figure file: .png, .svg or .pdf")->required();
  commands.push_back({cmd, [args] { return commandPlotSweep(*args); }});
}

}  // namespace slungsim::cli
