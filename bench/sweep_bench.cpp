// Experiments at scale (README, "Performance"): a 200-run sweep of 10 s runs with --jobs 1 and
// --jobs 2 against the same runs simulated back to back without any sweep machinery (the
// baseline, measured in the same process), the per-run overhead of the sweep (load, build,
// write) and the peak RSS of a long run and of a 1,000-run sweep as child processes.
//   usage: bench/sweep_bench [--runs 200] [--rss-runs 1000] [--long-s 10000]

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "studies/Experiment.hpp"
#include "studies/SweepRunner.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace {

namespace fs = std::filesystem;
using namespace slungsim;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// `count` 10 s hover runs that differ by a seed of noisy inputs.
std::string experimentYaml(int count) {
  return "name: bench\nbase: hover\nset:\n  duration_s: 10\n  input_noise.thrust_variance_N2: "
         "0.01\nseeds: " +
         std::to_string(count) + "\n";
}

/// Peak RSS [MB] of the CLI run with `args`, measured by GNU time (Debian `time`): the child's
/// own high-water mark. (wait4's ru_maxrss of a child forked from here would include this
/// process's pages from before its exec.)
double childPeakRssMb(const std::vector<std::string>& args, const fs::path& scratch) {
  const fs::path report = scratch / "rss.txt";
  std::string command = "/usr/bin/time -f %M -o '" + report.string() + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return -1.0;
  std::ifstream in(report);
  double kb = -1.0;
  in >> kb;
  return kb / 1024.0;
}

struct BenchArgs {
  int runs = 200, rss_runs = 1000;
  double long_s = 10000;
};

BenchArgs parseArgs(int argc, char** argv) {
  BenchArgs a;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) a.runs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--rss-runs")) a.rss_runs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--long-s")) a.long_s = std::atof(argv[i + 1]);
  }
  return a;
}

/// Baseline: the same scenarios simulated back to back, loaded once (outside the clock),
/// nothing written. Wall seconds.
double backToBackSeconds(const Experiment& e, const std::vector<SweepRun>& list) {
  std::vector<Scenario> scenarios;
  for (const SweepRun& r : list)
    scenarios.push_back(ScenarioLoader::loadFile(e.base_path, r.overrides));
  RunOptions quiet;
  quiet.keep_samples = false;
  const auto t0 = Clock::now();
  for (const Scenario& sc : scenarios) (void)runScenario(sc, quiet);
  return secondsSince(t0);
}

/// Wall seconds of the sweep as `slungsim sweep` runs it (validate, run, write, table).
double sweepSeconds(const Experiment& e, const std::vector<SweepRun>& list, const fs::path& scratch,
                    int jobs) {
  SweepOptions o;
  o.out_dir = (scratch / ("jobs" + std::to_string(jobs))).string();
  o.jobs = jobs;
  const auto t0 = Clock::now();
  validateRuns(e, list);
  (void)runSweep(e, list, o);
  return secondsSince(t0);
}

void printThroughput(int runs, double simulate_s, double jobs1_s, double jobs2_s) {
  const double overhead_ms = (jobs1_s - simulate_s) / runs * 1e3;
  std::printf("sweep of %d runs x 10 s simulated (hover, noisy inputs, summaries only)\n", runs);
  std::printf("  baseline: simulate back to back, nothing written  %8.2f s  (%.1f ms/run)\n",
              simulate_s, simulate_s / runs * 1e3);
  std::printf("  sweep --jobs 1 (validate + run + write + table)     %8.2f s\n", jobs1_s);
  std::printf(
      "  sweep --jobs 2                                      %8.2f s  (%.3f x jobs 1, "
      "efficiency %.2f)\n",
      jobs2_s, jobs2_s / jobs1_s, jobs1_s / (2 * jobs2_s));
  std::printf("  per-run overhead of the sweep (jobs 1 - baseline)   %8.2f ms/run\n", overhead_ms);
}

/// Peak RSS of the CLI `cli` on its own, in a long run and in a sweep of 1 s runs (the
/// experiment rewritten into `file`), printed.
void measureRss(const std::string& cli, const std::string& file, const fs::path& scratch,
                const BenchArgs& a) {
  const double baseline_rss = childPeakRssMb({cli, "--version"}, scratch);
  const double long_rss =
      childPeakRssMb({cli, "run", "hover", "--set", "duration_s=" + std::to_string(a.long_s),
                      "--out", (scratch / "long").string()},
                     scratch);
  std::ofstream(file) << experimentYaml(a.rss_runs)
                             .replace(experimentYaml(a.rss_runs).find("duration_s: 10"), 14,
                                      "duration_s: 1");
  const double sweep_rss = childPeakRssMb(
      {cli, "sweep", file, "--jobs", "2", "--out", (scratch / "rss").string()}, scratch);
  std::printf("peak RSS (child processes)\n");
  std::printf("  slungsim --version (program and libraries only)     %8.1f MB\n", baseline_rss);
  std::printf("  run hover, %.0f s with telemetry at 100 Hz          %8.1f MB\n", a.long_s,
              long_rss);
  std::printf("  sweep of %d runs (1 s each), --jobs 2              %8.1f MB\n", a.rss_runs,
              sweep_rss);
}

}  // namespace

int main(int argc, char** argv) {
  const BenchArgs a = parseArgs(argc, argv);
  const fs::path scratch =
      fs::temp_directory_path() / ("slungsim-sweep-bench-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  const std::string file = (scratch / "bench.yaml").string();
  std::ofstream(file) << experimentYaml(a.runs);
  const Experiment e = ExperimentLoader::loadFile(file);
  const std::vector<SweepRun> list = expandRuns(e);

  const double simulate_s = backToBackSeconds(e, list);
  const double jobs1_s = sweepSeconds(e, list, scratch, 1);
  const double jobs2_s = sweepSeconds(e, list, scratch, 2);
  printThroughput(a.runs, simulate_s, jobs1_s, jobs2_s);

  const std::string cli = (fs::path(argv[0]).parent_path().parent_path() / "slungsim").string();
  measureRss(cli, file, scratch, a);
  fs::remove_all(scratch);
  return 0;
}
