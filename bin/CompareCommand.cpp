// slungsim compare RUN_DIR...: finished runs' metrics side by side with their differences to
// the first (studies/RunComparison.hpp), as a terminal table, CSV or Markdown on stdout.

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "studies/RunComparison.hpp"

namespace slungsim::cli {
namespace {

struct CompareArgs {
  std::vector<std::string> run_dirs;
  bool csv = false, markdown = false;
};

int commandCompare(const CompareArgs& a) {
  if (a.run_dirs.size() < 2) {
    throw std::invalid_argument("compare: give at least two RUN_DIRs, got " +
                                std::to_string(a.run_dirs.size()));
  }
  std::vector<ComparedRun> runs;
  for (const std::string& dir : a.run_dirs) runs.push_back(readComparedRun(dir));
  const RunComparison c = compareRuns(runs);
  std::cout << (a.csv ? comparisonCsv(c) : a.markdown ? comparisonMarkdown(c) : comparisonText(c));
  return exit_code::kOk;
}

}  // namespace

void addCompareCommand(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* compare = app.add_subcommand(
      "compare",
      "finished runs' metrics side by side (from each RUN_DIR/summary.json; a sweep's runs are "
      "SWEEP/runs/ID), each labelled by its overrides, with the differences to the first run");
  compare->add_option("run_dirs", args->run_dirs, "two or more run folders")->required();
  CLI::Option* csv = compare->add_flag("--csv", args->csv, "CSV instead of a terminal table");
  compare->add_flag("--markdown", args->markdown, "a Markdown table instead")->excludes(csv);
  commands.push_back({compare, [args] { return commandCompare(*args); }});
}

}  // namespace slungsim::cli
