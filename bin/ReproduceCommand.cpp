// slungsim reproduce --out DIR: the paper's scenarios, figures and a claims-vs-measured report.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "studies/Reproduction.hpp"
#include "worlds/InputText.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim::cli {
namespace {

/// Every --case must name a known case: an unknown one would leave every claim "not measured".
void checkCases(const std::vector<std::string>& cases) {
  std::vector<std::string> known;
  for (const ReproductionCase& c : Reproduction::paperCases()) known.push_back(c.id);
  for (const std::string& id : cases) {
    if (std::find(known.begin(), known.end(), id) == known.end()) {
      throw ScenarioError("--case " + printable(id), "",
                          "unknown reproduction case" + didYouMean(id, known) +
                              " (known cases: " + joinNames(known) + ")");
    }
  }
}

int commandReproduce(const std::string& out_dir, const std::vector<std::string>& sets,
                     const std::vector<std::string>& cases, bool quick, double max_duration_s,
                     int jobs) {
  checkCases(cases);
  ReproductionOptions options;
  options.out_dir = out_dir;
  options.overrides = sets;
  options.only_cases = cases;
  // --quick used to cut every run to 18 s, which reversed verdicts (every claim reads its runs
  // to their end); it now runs the same horizons, two cases at a time.
  if (quick) options.jobs = Reproduction::kQuickJobs;
  if (jobs > 0) options.jobs = jobs;
  if (max_duration_s > 0) options.max_duration_s = max_duration_s;
  options.stop_requested = &stopRequested();
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  const ReproductionResult result = Reproduction::run(options);
  std::cout << Reproduction::claimsTable(result);
  std::cerr << "report: " << result.report_path << " (" << result.figures.size() << " figures)\n";
  return result.interrupted ? exit_code::kInterrupted : exit_code::kOk;
}

}  // namespace

void addReproduceCommand(CLI::App& app, CommandList& commands) {
  struct Args {
    std::string out_dir = "repro";
    std::vector<std::string> sets, cases;
    bool quick = false;
    double max_duration_s = 0.0;
    int jobs = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* reproduce = app.add_subcommand(
      "reproduce",
      "run the paper's scenarios; write runs/, figures/*.png and report.md (claims vs measured)");
  reproduce->add_option("--out", args->out_dir, "output folder")->capture_default_str();
  reproduce->add_option("--set", args->sets,
                        "override applied to every case: key.path=value (repeatable)");
  reproduce->add_flag("--quick", args->quick,
                      "for CI: the same runs and verdicts, two cases at a time (= --jobs 2)");
  reproduce->add_option("--jobs", args->jobs, "cases run at once (default 1)")
      ->check(CLI::Range(1, 64));
  reproduce
      ->add_option("--max-duration", args->max_duration_s,
                   "cut every run to this many seconds (claims on cut runs: not judged)")
      ->check(CLI::PositiveNumber);
  reproduce->add_option("--case", args->cases, "run only these case ids (repeatable)");
  commands.push_back({reproduce, [args] {
                        return commandReproduce(args->out_dir, args->sets, args->cases, args->quick,
                                                args->max_duration_s, args->jobs);
                      }});
}

}  // namespace slungsim::cli
