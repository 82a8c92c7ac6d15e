#include "studies/SweepRunner.hpp"

#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/OutputFiles.hpp"
#include "studies/SweepResults.hpp"
#include "studies/SweepRows.hpp"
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

/// The folder holds this experiment (or nothing yet); writes its manifest, run by run.
void prepareFolder(const std::string& out_dir, const SweepManifest& manifest, const RunList& list) {
  const fs::path exp = fs::path(out_dir) / "experiment.json";
  refuseOtherExperiment(out_dir, manifest.name, manifest.hash);
  if (manifest.output == SweepOutput::Rows) {
    fs::create_directories(out_dir);
    writeStreamAtomically(exp.string(), [&](std::ostream& o) { o << manifestJson(manifest); });
    return;
  }
  fs::create_directories(fs::path(out_dir) / "runs");
  writeStreamAtomically(exp.string(),
                        [&](std::ostream& o) { writeManifestJson(o, manifest, list); });
  writeStreamAtomically((fs::path(out_dir) / "manifest.csv").string(),
                        [&](std::ostream& o) { writeManifestCsv(o, manifest, list); });
}

/// A folder of this experiment kept the other way (--output) is refused: its files would mix.
void refuseOtherOutput(const std::string& out_dir, SweepOutput output) {
  const fs::path exp = fs::path(out_dir) / "experiment.json";
  if (!fs::exists(exp) || readManifest(exp.string()).output == output) return;
  throw ScenarioError(out_dir, "",
                      std::string("holds this experiment with --output ") +
                          (output == SweepOutput::Rows ? "runs" : "rows") +
                          ": use the same --output, or another --out");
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

void validateRuns(const RunList& list, int shard_index, int shard_count,
                  const std::function<void(std::size_t)>& on_run) {
  const Experiment& e = list.experiment();
  if (const auto repeat = list.firstRepeatedRun()) {
    // The loader rejects values listed twice in grid and zip lists, with both positions; what
    // is left are random draws that repeat (a choice among few values).
    std::ostringstream why;
    describeRun(why, list.at(repeat->first));
    const auto drawn =
        e.random.empty() ? e.key_locations.end() : e.key_locations.find(e.random.front().key);
    throw ScenarioError(drawn == e.key_locations.end() ? e.source_path : drawn->second, "",
                        why.str() + " is identical to run " + std::to_string(repeat->second) +
                            ": the random draws repeat a combination");
  }
  for (std::size_t i = static_cast<std::size_t>(shard_index); i < list.size();
       i += static_cast<std::size_t>(shard_count)) {
    const SweepRun run = list.at(i);
    if (on_run) on_run(i);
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

void validateRuns(const Experiment& e, const std::vector<SweepRun>& runs) {
  (void)runs;  // expandRuns(e): the list makes them again
  validateRuns(RunList(e));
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

/// Which runs of the experiment have a valid row in one of DIR's rows files (any shard's); a
/// corrupt line is reported and its run made again.
std::vector<bool> runsWithRows(const std::string& out_dir, const std::string& hash,
                               std::size_t run_count, SweepReport& report) {
  std::vector<bool> have(run_count, false);
  for (const std::string& file : rowsFiles(out_dir)) {
    const RowsScan scan = scanRowsFile(file, hash, run_count,
                                       [&](const ResultRow& row, auto) { have[row.index] = true; });
    for (const std::string& c : scan.corrupt) report.corrupt.push_back(c);
  }
  return have;
}

/// The runs of this shard still to make, one flag per run of the shard (run K + p N). What a
/// resume keeps is checked before anything runs or is written: a corrupt summary's run is made
/// again, a kept summary with a value that is not a number stops the sweep. Counts the shard's
/// runs and the kept ones in `report`.
std::vector<bool> runsToMake(const RunList& list, const SweepOptions& o, const std::string& hash,
                             SweepReport& report) {
  const bool rows = o.output == SweepOutput::Rows;
  const std::vector<bool> have_row =
      rows && o.resume ? runsWithRows(o.out_dir, hash, list.size(), report) : std::vector<bool>();
  std::vector<bool> todo;
  for (std::size_t i = static_cast<std::size_t>(o.shard_index); i < list.size();
       i += static_cast<std::size_t>(o.shard_count)) {
    ++report.in_shard;
    bool kept = false;
    if (rows) {
      kept = !have_row.empty() && have_row[i];
    } else if (o.resume) {
      const RunSummary summary = readRunSummary(o.out_dir, list.at(i), hash);
      if (summary.state == RunSummary::State::Complete) checkSummaryValues(summary);
      if (summary.state == RunSummary::State::Corrupt)
        report.corrupt.push_back(summary.path + ": " + summary.reason);
      kept = summary.state == RunSummary::State::Complete;
    }
    report.skipped += kept ? 1 : 0;
    todo.push_back(!kept);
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

/// What a worker hands back of one run: its status and, with --output rows, its row's line.
struct Finished {
  bool made = false;
  std::string status, row_line;
};

/// One run, kept as options.output says.
Finished makeRun(const Experiment& e, const std::string& hash, const SweepRun& run,
                 const SweepOptions& o) {
  const Scenario sc = ScenarioLoader::loadFile(e.base_path, run.overrides);
  RunOptions ro = sweepRunOptions(e, hash, run, o.out_dir);
  Finished f;
  f.made = true;
  if (o.output == SweepOutput::Runs) {
    // No stop flag: a run in flight finishes, so every run folder is a whole run.
    f.status = toString(runScenario(sc, ro).result.status);
    return f;
  }
  ro.out_dir.clear();  // nothing but the row
  const RunOutput out = runScenario(sc, ro);
  f.status = toString(out.result.status);
  f.row_line = rowLine(resultRow(run, summaryJson(sc, out, ro.labels), "run " + run.id), hash);
  return f;
}

/// The shard's runs still to make, made from their indices one at a time (serially, in order)
/// by a pipeline with at most 2 x jobs runs in flight, run on `jobs` threads, and handed to
/// `finished` one at a time. A stop request starts no new run.
void runPipeline(const RunList& list, const std::vector<bool>& todo, const SweepOptions& o,
                 const std::function<Finished(const SweepRun&)>& make,
                 const std::function<void(const Finished&)>& finished) {
  const auto k = static_cast<std::size_t>(o.shard_index);
  const auto n = static_cast<std::size_t>(o.shard_count);
  auto stopped = [&] { return o.stop_requested && o.stop_requested->load(); };
  std::size_t p = 0;
  tbb::task_arena arena(o.jobs);
  arena.execute([&] {
    tbb::parallel_pipeline(
        static_cast<std::size_t>(2 * o.jobs),
        tbb::make_filter<void, SweepRun>(tbb::filter_mode::serial_in_order,
                                         [&](tbb::flow_control& fc) {
                                           while (p < todo.size() && !todo[p]) ++p;
                                           if (p >= todo.size() || stopped()) {
                                             fc.stop();
                                             return SweepRun{};
                                           }
                                           return list.at(k + (p++) * n);
                                         }) &
            tbb::make_filter<SweepRun, Finished>(
                tbb::filter_mode::parallel,
                [&](const SweepRun& run) { return stopped() ? Finished{} : make(run); }) &
            tbb::make_filter<Finished, void>(tbb::filter_mode::serial_out_of_order,
                                             [&](const Finished& f) {
                                               if (f.made) finished(f);
                                             }));
  });
}

/// The table, once this folder holds every run of the experiment: read summary by summary.
void writeResultsIfComplete(const RunList& list, const SweepManifest& manifest,
                            const std::string& out_dir, SweepReport& report) {
  if (manifest.output == SweepOutput::Rows) {
    const MergeReport merged = mergeRowFolders({out_dir}, manifest, out_dir);
    report.complete_in_folder = merged.complete;
    report.wrote_results = !merged.results_path.empty();
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    report.complete_in_folder += runIsComplete(out_dir, list.at(i), manifest.hash) ? 1 : 0;
  }
  if (report.complete_in_folder != list.size()) return;
  writeStreamAtomically((fs::path(out_dir) / "results.csv").string(), [&](std::ostream& csv) {
    writeResultsCsv(csv, manifest.swept_keys, list.size(), [&](std::size_t i) {
      const SweepRun run = list.at(i);
      const RunSummary s = readRunSummary(out_dir, run, manifest.hash);
      return resultRow(run, s.text, s.path);
    });
  });
  report.wrote_results = true;
}

}  // namespace

SweepReport runSweep(const RunList& list, const SweepOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  const Experiment& e = list.experiment();
  if (options.output == SweepOutput::Rows && e.keep_telemetry) {
    throw ScenarioError(e.source_path, "outputs",
                        "--output rows keeps only each run's results row, and this experiment "
                        "keeps telemetry: use --output runs");
  }
  const auto start = std::chrono::steady_clock::now();
  const SweepManifest manifest = manifestHeader(list, experimentHash(list), options.output);
  refuseOtherExperiment(options.out_dir, manifest.name, manifest.hash);
  refuseOtherOutput(options.out_dir, options.output);
  SweepReport report;
  const std::vector<bool> todo = runsToMake(list, options, manifest.hash, report);
  prepareFolder(options.out_dir, manifest, list);
  std::unique_ptr<RowsAppender> rows;
  if (options.output == SweepOutput::Rows) {
    rows = std::make_unique<RowsAppender>(
        rowsFilePath(options.out_dir, options.shard_index, options.shard_count), options.resume);
  }
  std::size_t done = report.skipped;
  runPipeline(
      list, todo, options,
      [&](const SweepRun& run) { return makeRun(e, manifest.hash, run, options); },
      [&](const Finished& f) {
        if (rows) rows->append(f.row_line);  // flushed to the file before the run counts
        ++report.ran;
        ++report.statuses[f.status];
        ++done;
        if (options.on_progress) options.on_progress(done, report.in_shard);
      });
  rows.reset();
  report.remaining = report.in_shard - report.skipped - report.ran;
  report.interrupted = report.remaining > 0;
  writeResultsIfComplete(list, manifest, options.out_dir, report);
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

SweepReport runSweep(const Experiment& e, const std::vector<SweepRun>& runs,
                     const SweepOptions& options) {
  (void)runs;  // expandRuns(e): the list makes them again
  return runSweep(RunList(e), options);
}

}  // namespace slungsim
