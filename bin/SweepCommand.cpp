// slungsim sweep FILE | sweep merge DIR... | sweep slurm FILE: experiments (studies/).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "Command.hpp"
#include "ExitCodes.hpp"
#include "engine/OutputFiles.hpp"
#include "studies/Experiment.hpp"
#include "studies/SlurmScript.hpp"
#include "studies/SweepResults.hpp"
#include "studies/SweepRunner.hpp"

namespace slungsim::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string file, out_dir, shard = "0/1", output = "runs";
  int jobs = 1;
  bool resume = false, dry_run = false;
};

void printDryRun(const RunList& runs, int k, int n) {
  const Experiment& e = runs.experiment();
  std::cout << "experiment " << e.name << " | base " << e.base << " | " << runs.size()
            << " runs | hash " << experimentHash(runs) << "\n";
  for (std::size_t i = static_cast<std::size_t>(k); i < runs.size();
       i += static_cast<std::size_t>(n)) {
    const SweepRun r = runs.at(i);
    std::cout << r.index << " " << r.id;
    for (const auto& [key, value] : r.values) std::cout << " " << key << "=" << value;
    if (r.has_seed) std::cout << " seed=" << r.seed;
    std::cout << "\n";
  }
}

/// "37/200 runs | 4.1 runs/s | ETA 40 s", redrawn in place; only on a terminal.
std::function<void(std::size_t, std::size_t)> progressLine() {
  if (!::isatty(STDERR_FILENO)) return {};
  const auto start = std::chrono::steady_clock::now();
  return [start](std::size_t done, std::size_t total) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = s > 0 ? static_cast<double>(done) / s : 0.0;
    std::cerr << "\rsweep: " << done << "/" << total << " runs | " << std::fixed
              << std::setprecision(1) << rate << " runs/s | ETA "
              << (rate > 0 ? static_cast<double>(total - done) / rate : 0.0) << " s   "
              << std::defaultfloat << std::flush;
    if (done == total) std::cerr << "\n";
  };
}

/// `text` as one word of a shell command line (quoted only when it needs to be).
std::string shellWord(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_./+-=:,@%") == std::string::npos;
  if (plain) return text;
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The folder of shard i when shard k's is `dir`: the one number k in dir's last name replaced
/// by i (out/s1 -> out/s0, out/s2). Empty when that name does not hold k exactly once.
std::string siblingShardFolder(const std::string& dir, int k, int i) {
  const fs::path p = fs::path(dir).lexically_normal();
  const std::string name = (p.has_filename() ? p : p.parent_path()).filename().string();
  const std::string wanted = std::to_string(k);
  std::size_t at = std::string::npos, count = 0;
  for (std::size_t b = 0; b < name.size();) {
    if (!std::isdigit(static_cast<unsigned char>(name[b]))) {
      ++b;
      continue;
    }
    std::size_t e = b;
    while (e < name.size() && std::isdigit(static_cast<unsigned char>(name[e]))) ++e;
    if (name.compare(b, e - b, wanted) == 0 && e - b == wanted.size()) {
      at = b;
      ++count;
    }
    b = e;
  }
  if (count != 1) return "";
  const std::string sibling =
      name.substr(0, at) + std::to_string(i) + name.substr(at + wanted.size());
  return ((p.has_filename() ? p : p.parent_path()).parent_path() / sibling).string();
}

/// What to do once shard k of n is done and the folder does not hold the whole experiment.
void printMergeHint(const std::string& dir, int k, int n, const SweepReport& r, std::size_t total) {
  std::cerr << "shard " << k << "/" << n << " done; " << r.complete_in_folder << " of the " << total
            << " runs are in " << dir << ".\n";
  if (r.complete_in_folder > r.in_shard) {
    std::cerr << "Other shards write into this folder too: the last one to finish writes its "
                 "results.csv (or, once all are done: slungsim sweep merge "
              << shellWord(dir) << ")\n";
    return;
  }
  std::cerr << "When every shard is done, merge their folders (each shard its own --out):\n  "
               "slungsim sweep merge";
  for (int i = 0; i < n; ++i) {
    const std::string folder = i == k ? dir : siblingShardFolder(dir, k, i);
    std::cerr << " "
              << (folder.empty() ? "<folder of shard " + std::to_string(i) + ">"
                                 : shellWord(folder));
  }
  std::cerr << "\n(if every shard writes into " << dir
            << ", the last one to finish writes its results.csv)\n";
}

int commandSweep(const SweepArgs& a) {
  const auto [k, n] = parseShard(a.shard, [](const char* name) { return std::getenv(name); });
  if (a.jobs < 1 || a.jobs > 1024) throw std::invalid_argument("--jobs must be in [1, 1024]");
  if (a.output != "runs" && a.output != "rows") {
    throw std::invalid_argument("--output takes runs or rows, got '" + a.output + "'");
  }
  const Experiment e = ExperimentLoader::loadFile(a.file);
  const RunList runs(e);
  validateRuns(runs, k, n);  // every run of this shard, before anything is written
  if (a.dry_run) {
    printDryRun(runs, k, n);
    return exit_code::kOk;
  }
  if (a.out_dir.empty())
    throw std::invalid_argument("--out DIR is required (except with --dry-run)");
  SweepOptions options;
  options.out_dir = a.out_dir;
  options.jobs = a.jobs;
  options.shard_index = k;
  options.shard_count = n;
  options.resume = a.resume;
  options.output = a.output == "rows" ? SweepOutput::Rows : SweepOutput::Runs;
  options.stop_requested = &stopRequested();
  options.on_progress = progressLine();
  std::cerr << "sweep " << e.name << ": " << runs.size() << " runs";
  if (n > 1) std::cerr << ", shard " << k << "/" << n;
  std::cerr << ", " << a.jobs << " jobs -> " << a.out_dir << "\n";
  const SweepReport r = runSweep(runs, options);
  for (const std::string& c : r.corrupt) std::cerr << "corrupt: " << c << " (run again)\n";
  std::cerr << "ran " << r.ran << ", skipped " << r.skipped << " complete, " << r.remaining
            << " remaining of " << r.in_shard << " in " << r.wall_time_s << " s";
  for (const auto& [status, count] : r.statuses) std::cerr << " | " << status << " " << count;
  std::cerr << "\n";
  if (r.wrote_results) {
    std::cerr << "wrote " << a.out_dir << "/results.csv\n";
  } else if (!r.interrupted) {
    printMergeHint(a.out_dir, k, n, r, runs.size());
  }
  if (r.interrupted) {
    std::cerr << "interrupted: every completed run is kept; finish with --resume\n";
    return exit_code::kInterrupted;
  }
  return exit_code::kOk;
}

int commandMerge(const std::vector<std::string>& dirs, std::string out_dir) {
  if (out_dir.empty()) out_dir = dirs.front();
  const MergeReport r = mergeSweeps(dirs, out_dir);
  for (const std::string& c : r.corrupt) std::cerr << "corrupt: " << c << "\n";
  for (const std::string& t : r.torn) std::cerr << "torn: " << t << "\n";
  for (const std::string& id : r.duplicated) {
    std::cerr << "duplicated: run " << id << " is complete in more than one folder (first kept)\n";
  }
  auto list = [](const char* what, const std::vector<std::string>& ids, std::size_t count) {
    std::cerr << "error: " << count << " runs " << what << " (no results.csv written):";
    for (const std::string& id : ids) std::cerr << " " << id;
    if (count > ids.size()) std::cerr << " ... (" << count - ids.size() << " more)";
    std::cerr << "\n";
  };
  if (!r.missing.empty())
    list("are missing", r.missing, std::max(r.missing_count, r.missing.size()));
  if (!r.unusable.empty()) list("have only corrupt summaries", r.unusable, r.unusable.size());
  if (!r.missing.empty() || !r.unusable.empty()) {
    std::cerr << "run their shards again with --resume, then merge\n";
    return exit_code::kInternalError;
  }
  std::cerr << "wrote " << r.results_path << "\n";
  return exit_code::kOk;
}

int commandSlurm(const std::string& file, SlurmOptions o) {
  const Experiment e = ExperimentLoader::loadFile(file);
  const RunList runs(e);
  validateRuns(runs);  // every run, once here: else every array task would fail on the cluster
  checkSlurmOptions(o);
  // Else every array task would fail on the cluster, after waiting in the queue.
  refuseOtherExperiment(o.out_dir, e.name, experimentHash(runs));
  o.slungsim_path = fs::canonical("/proc/self/exe").string();
  o.experiment_path = fs::absolute(file).lexically_normal().string();
  o.out_dir = fs::absolute(o.out_dir).lexically_normal().string();
  o.name = e.name;
  fs::create_directories(fs::path(o.out_dir) / "logs");
  writeFileAtomically(o.out_dir + "/sweep.sbatch", slurmArrayScript(o));
  writeFileAtomically(o.out_dir + "/merge.sbatch", slurmMergeScript(o));
  std::cerr << "wrote " << o.out_dir << "/sweep.sbatch (" << o.tasks << " array tasks for "
            << runs.size() << " runs) and merge.sbatch; submit with:\n";
  std::cout << slurmSubmitCommand(o) << "\n";
  return exit_code::kOk;
}

}  // namespace

void addSweepCommand(CLI::App& app, CommandList& commands) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run an experiment file (grid, zip, random draws, seeds) in parallel or as shards");
  sweep->require_subcommand(0, 1);
  sweep->add_option("experiment", a->file, "experiment file (YAML; required unless merge/slurm)");
  sweep->add_option("--out", a->out_dir, "output folder (required, except with --dry-run)");
  sweep->add_option("--jobs", a->jobs, "runs at once")->capture_default_str();
  sweep->add_option("--shard", a->shard, "K/N: only runs with index % N == K; or 'slurm'")
      ->capture_default_str();
  sweep->add_flag("--resume", a->resume, "skip runs whose summary (or row) is complete");
  sweep
      ->add_option("--output", a->output,
                   "runs: a folder per run (runs/ID/summary.json); rows: only each run's "
                   "results row, appended to one file per shard (rows-K-of-N.jsonl)")
      ->capture_default_str();
  sweep->add_flag("--dry-run", a->dry_run,
                  "check every run of the shard and print them; run nothing");

  auto m = std::make_shared<std::pair<std::vector<std::string>, std::string>>();
  CLI::App* merge = sweep->add_subcommand("merge", "merge shard folders into one results.csv");
  merge->add_option("dirs", m->first, "sweep folders of one experiment")->required();
  merge->add_option("--out", m->second, "where results.csv goes (default: the first folder)");

  auto s = std::make_shared<std::pair<std::string, SlurmOptions>>();
  CLI::App* slurm = sweep->add_subcommand("slurm", "write a Slurm job-array script for a sweep");
  slurm->add_option("experiment", s->first, "experiment file (YAML)")->required();
  slurm->add_option("--out", s->second.out_dir, "output folder (on the cluster's shared FS)")
      ->required();
  slurm->add_option("--tasks", s->second.tasks, "array tasks (shards)")->required();
  slurm->add_option("--partition", s->second.partition, "Slurm partition");
  slurm->add_option("--time", s->second.time_limit, "time limit per task, HH:MM:SS");
  slurm->add_option("--cpus-per-task", s->second.cpus_per_task, "CPUs (= --jobs) per task")
      ->capture_default_str();
  slurm->add_option("--output", s->second.output, "each task's sweep --output: runs or rows")
      ->check(CLI::IsMember({"runs", "rows"}))
      ->capture_default_str();

  commands.push_back({sweep, [a, m, s, sweep, merge, slurm] {
                        if (merge->parsed()) return commandMerge(m->first, m->second);
                        if (slurm->parsed()) return commandSlurm(s->first, s->second);
                        if (a->file.empty()) {
                          throw std::invalid_argument("sweep needs an experiment file");
                        }
                        (void)sweep;
                        return commandSweep(*a);
                      }});
}

}  // namespace slungsim::cli
