#include "studies/SweepRunner.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/OutputFiles.hpp"
#include "studies/SweepResults.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

fs::path runDir(const std::string& out_dir, const SweepRun& run) {
  return fs::path(out_dir) / "runs" / run.id;
}

/// The experiment key behind the override that an error names ("--set grid.key=..."), so the
/// message can point into the experiment file.
std::string experimentLocation(const Experiment& e, const ScenarioError& error) {
  auto it = e.key_locations.find(error.key());
  if (it != e.key_locations.end()) return it->second;
  for (const auto& [key, where] : e.key_locations) {
    if (error.location().find("--set " + key + "=") == 0) return where;
  }
  return e.source_path;
}

void describeRun(std::ostringstream& out, const SweepRun& run) {
  out << "run " << run.index << " (" << run.id << ":";
  for (const auto& [key, value] : run.values) out << " " << key << "=" << value;
  if (run.has_seed) out << " seed=" << run.seed;
  out << ")";
}

/// The folder holds this experiment (or nothing yet); writes its manifest.
void prepareFolder(const std::string& out_dir, const SweepManifest& manifest) {
  const fs::path exp = fs::path(out_dir) / "experiment.json";
  refuseOtherExperiment(out_dir, manifest.name, manifest.hash);
  fs::create_directories(fs::path(out_dir) / "runs");
  writeFileAtomically(exp.string(), manifestJson(manifest));
  writeFileAtomically((fs::path(out_dir) / "manifest.csv").string(), manifestCsv(manifest));
}

}  // namespace

void refuseOtherExperiment(const std::string& out_dir, const std::string& name,
                           const std::string& hash) {
  const fs::path exp = fs::path(out_dir) / "experiment.json";
  if (!fs::exists(exp)) return;
  const SweepManifest there = readManifest(exp.string());
  if (there.hash != hash) {
    throw ScenarioError(out_dir, "",
                        "already holds another experiment ('" + there.name + "', hash " +
                            there.hash + "); this one is '" + name + "', hash " + hash +
                            ": use another --out");
  }
}

void validateRuns(const Experiment& e, const std::vector<SweepRun>& runs) {
  std::map<std::string, std::size_t> ids;
  for (const SweepRun& run : runs) {
    if (auto [it, fresh] = ids.emplace(run.id, run.index); !fresh) {
      // The loader rejects values listed twice in grid and zip lists, with both positions; what
      // is left are random draws that repeat (a choice among few values).
      std::ostringstream why;
      describeRun(why, run);
      const auto drawn =
          e.random.empty() ? e.key_locations.end() : e.key_locations.find(e.random.front().key);
      throw ScenarioError(drawn == e.key_locations.end() ? e.source_path : drawn->second, "",
                          why.str() + " is identical to run " + std::to_string(it->second) +
                              ": the random draws repeat a combination");
    }
    try {
      const Scenario sc = ScenarioLoader::loadFile(e.base_path, run.overrides);
      (void)buildSimulation(sc);  // the engine's own checks too
    } catch (const ScenarioError& error) {
      std::ostringstream why;
      describeRun(why, run);
      throw ScenarioError(experimentLocation(e, error), error.key(),
                          why.str() + ": " + error.what());
    } catch (const std::invalid_argument& error) {
      std::ostringstream why;
      describeRun(why, run);
      throw ScenarioError(e.source_path, "", why.str() + ": invalid parameter: " + error.what());
    }
  }
}

bool runIsComplete(const std::string& out_dir, const SweepRun& run, const std::string& hash) {
  return readRunSummary(out_dir, run, hash).state == RunSummary::State::Complete;
}

std::pair<int, int> parseShard(const std::string& text,
                               const std::function<const char*(const char*)>& env) {
  auto whole = [](const std::string& s, const char* what) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
      throw std::invalid_argument(std::string(what) + " must be a whole number, got '" + s + "'");
    }
    return std::stoi(s);
  };
  int k = 0, n = 0;
  if (text == "slurm") {
    const char* id = env("SLURM_ARRAY_TASK_ID");
    if (id == nullptr) {
      throw std::invalid_argument(
          "--shard slurm: SLURM_ARRAY_TASK_ID is not set (not an array job)");
    }
    const char* min = env("SLURM_ARRAY_TASK_MIN");
    const char* max = env("SLURM_ARRAY_TASK_MAX");
    const char* count = env("SLURM_ARRAY_TASK_COUNT");
    const int lo = min ? whole(min, "SLURM_ARRAY_TASK_MIN") : 0;
    k = whole(id, "SLURM_ARRAY_TASK_ID") - lo;
    if (count) {
      n = whole(count, "SLURM_ARRAY_TASK_COUNT");
    } else if (max) {
      n = whole(max, "SLURM_ARRAY_TASK_MAX") - lo + 1;
    } else {
      throw std::invalid_argument("--shard slurm: SLURM_ARRAY_TASK_COUNT is not set");
    }
  } else {
    const auto slash = text.find('/');
    if (slash == std::string::npos) {
      throw std::invalid_argument("--shard takes K/N (0 <= K < N) or 'slurm', got '" + text + "'");
    }
    k = whole(text.substr(0, slash), "shard K");
    n = whole(text.substr(slash + 1), "shard N");
  }
  if (n < 1 || k < 0 || k >= n) {
    throw std::invalid_argument("shard " + std::to_string(k) + "/" + std::to_string(n) +
                                " does not exist: K must be in [0, N) and N >= 1");
  }
  return {k, n};
}

namespace {

/// The runs of this shard still to make. What a resume keeps is checked before anything runs or
/// is written: a corrupt summary's run is made again, a kept summary with a value that is not a
/// number stops the sweep. Counts the shard's runs and the kept ones in `report`.
std::vector<const SweepRun*> runsToMake(const std::vector<SweepRun>& runs,
                                        const SweepOptions& options, const std::string& hash,
                                        SweepReport& report) {
  std::vector<const SweepRun*> todo;
  for (const SweepRun& run : runs) {
    if (static_cast<int>(run.index % options.shard_count) != options.shard_index) continue;
    ++report.in_shard;
    const RunSummary kept =
        options.resume ? readRunSummary(options.out_dir, run, hash) : RunSummary{};
    if (kept.state == RunSummary::State::Complete) {
      checkSummaryValues(kept);
      ++report.skipped;
      continue;
    }
    if (kept.state == RunSummary::State::Corrupt)
      report.corrupt.push_back(kept.path + ": " + kept.reason);
    todo.push_back(&run);
  }
  return todo;
}

/// Where one run of the sweep writes, what it keeps, and the labels its summary carries.
RunOptions sweepRunOptions(const Experiment& e, const std::string& hash, const SweepRun& run,
                           const std::string& out_dir) {
  RunOptions ro;
  ro.out_dir = runDir(out_dir, run).string();
  ro.keep_samples = false;
  ro.write_telemetry = e.keep_telemetry;
  ro.labels = {{"experiment", e.name},
               {"experiment_hash", hash},
               {"run_id", run.id},
               {"run_index", std::to_string(run.index)}};
  return ro;
}

/// `run_one` on every run of `todo`, on `jobs` threads, one run per task.
void runInParallel(const std::vector<const SweepRun*>& todo, int jobs,
                   const std::function<void(const SweepRun&)>& run_one) {
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, todo.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i < r.end(); ++i) run_one(*todo[i]);
        },
        tbb::simple_partitioner());
  });
}

/// The table, once this folder holds every run of the experiment.
void writeResultsIfComplete(const std::vector<SweepRun>& runs, const SweepManifest& manifest,
                            const std::string& out_dir, SweepReport& report) {
  std::vector<RunSummary> summaries;
  for (const SweepRun& run : runs) {
    RunSummary s = readRunSummary(out_dir, run, manifest.hash);
    if (s.state == RunSummary::State::Complete) summaries.push_back(std::move(s));
  }
  report.complete_in_folder = summaries.size();
  if (summaries.size() == runs.size()) {
    writeFileAtomically((fs::path(out_dir) / "results.csv").string(),
                        resultsCsv(manifest, summaries));
    report.wrote_results = true;
  }
}

}  // namespace

SweepReport runSweep(const Experiment& e, const std::vector<SweepRun>& runs,
                     const SweepOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  const auto start = std::chrono::steady_clock::now();
  const SweepManifest manifest = makeManifest(e, runs);
  refuseOtherExperiment(options.out_dir, manifest.name, manifest.hash);
  SweepReport report;
  const std::vector<const SweepRun*> todo = runsToMake(runs, options, manifest.hash, report);
  prepareFolder(options.out_dir, manifest);
  std::mutex mutex;
  std::size_t done = report.skipped;
  runInParallel(todo, options.jobs, [&](const SweepRun& run) {
    if (options.stop_requested && options.stop_requested->load()) return;
    const Scenario sc = ScenarioLoader::loadFile(e.base_path, run.overrides);
    // No stop flag: a run in flight finishes, so every run folder is a whole run.
    const RunOutput out = runScenario(sc, sweepRunOptions(e, manifest.hash, run, options.out_dir));
    const std::lock_guard<std::mutex> lock(mutex);
    ++report.ran;
    ++report.statuses[std::string(toString(out.result.status))];
    ++done;
    if (options.on_progress) options.on_progress(done, report.in_shard);
  });
  report.remaining = report.in_shard - report.skipped - report.ran;
  report.interrupted = report.remaining > 0;
  writeResultsIfComplete(runs, manifest, options.out_dir, report);
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace slungsim
