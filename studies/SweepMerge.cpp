// `sweep merge`: shard folders of one experiment into one whole sweep folder (SweepResults.hpp).

#include "studies/SweepResults.hpp"

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/OutputFiles.hpp"
#include "studies/SweepRows.hpp"
#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

/// OUT/runs/ID gets the files of the copy used from a shard's folder (unless it is that
/// folder): hard links, copies across file systems, each put in place by rename, summary.json
/// last so that the run is complete only once its telemetry is there.
void linkRun(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::equivalent(from, to, ec)) return;
  fs::create_directories(to);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(from)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.find(".tmp") == std::string::npos) {
      files.push_back(entry.path());
    }
  }
  std::stable_partition(files.begin(), files.end(),
                        [](const fs::path& f) { return f.filename() != "summary.json"; });
  for (const fs::path& file : files) {
    const fs::path target = to / file.filename();
    if (fs::equivalent(file, target, ec)) continue;  // linked by an earlier merge
    const std::string tmp = temporaryPathFor(target.string());
    fs::remove(tmp, ec);
    fs::create_hard_link(file, tmp, ec);
    if (ec) fs::copy_file(file, tmp);
    fs::rename(tmp, target);
  }
}

/// The manifests of `dirs`, refusing folders of different experiments.
std::vector<SweepManifest> sameExperimentManifests(const std::vector<std::string>& dirs) {
  std::vector<SweepManifest> manifests;
  for (const std::string& d : dirs) {
    manifests.push_back(readManifest((fs::path(d) / "experiment.json").string()));
    if (manifests.back().hash != manifests.front().hash) {
      throw ScenarioError(d, "",
                          "holds another experiment (hash " + manifests.back().hash + ", '" +
                              manifests.back().name + "') than " + dirs.front() + " (hash " +
                              manifests.front().hash + ", '" + manifests.front().name +
                              "'); refusing to mix them");
    }
  }
  return manifests;
}

/// The number of different files among the complete summaries found for one run: the same
/// folder named twice, or a merged folder's link to a shard's file, is one copy.
std::size_t distinctCopies(const std::vector<std::pair<std::string, RunSummary>>& found) {
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < found.size(); ++i) {
    std::error_code ec;
    bool seen = false;
    for (std::size_t j = 0; j < i && !seen; ++j) {
      seen = fs::equivalent(found[i].second.path, found[j].second.path, ec);
    }
    distinct += seen ? 0 : 1;
  }
  return distinct;
}

/// One run's complete summary from the first folder that has one, with the folder; notes in
/// `report` corrupt copies, more than one copy, and a run with no usable summary (then false).
bool findRun(const SweepRun& run, const std::vector<std::string>& dirs, const std::string& hash,
             MergeReport& report, std::pair<std::string, RunSummary>& taken) {
  std::vector<std::pair<std::string, RunSummary>> found;
  bool corrupt = false;
  for (const std::string& d : dirs) {
    RunSummary s = readRunSummary(d, run, hash);
    if (s.state == RunSummary::State::Corrupt) {
      report.corrupt.push_back(s.path + ": " + s.reason);
      corrupt = true;
    } else if (s.state == RunSummary::State::Complete) {
      found.emplace_back(d, std::move(s));
    }
  }
  const std::size_t distinct = distinctCopies(found);
  if (found.empty()) {
    (corrupt ? report.unusable : report.missing).push_back(run.id);
    return false;
  }
  if (distinct > 1) report.duplicated.push_back(run.id);
  taken = std::move(found.front());
  return true;
}

}  // namespace

MergeReport mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw ScenarioError("sweep merge", "", "give at least one sweep folder");
  const std::vector<SweepManifest> manifests = sameExperimentManifests(dirs);
  const SweepManifest& m = manifests.front();
  for (std::size_t i = 0; i < manifests.size(); ++i) {
    if (manifests[i].output != m.output) {
      throw ScenarioError(dirs[i], "",
                          "was made with another --output than " + dirs.front() +
                              " (rows and run folders); merge folders of one kind");
    }
  }
  if (m.output == SweepOutput::Rows) return mergeRowFolders(dirs, m, out_dir);
  MergeReport report;
  std::vector<std::size_t> sources;  ///< the folder each summary is taken from, by run
  for (const SweepRun& run : m.runs) {
    std::pair<std::string, RunSummary> taken;
    if (!findRun(run, dirs, m.hash, report, taken)) continue;
    sources.push_back(
        static_cast<std::size_t>(std::find(dirs.begin(), dirs.end(), taken.first) - dirs.begin()));
  }
  report.complete = sources.size();
  report.missing_count = report.missing.size();
  if (!report.missing.empty() || !report.unusable.empty()) return report;
  // The table first, summary by summary, into a temporary: a bad value throws before anything
  // is written (the temporary is removed).
  const std::string out = (fs::path(out_dir) / "results.csv").string();
  fs::create_directories(fs::path(out_dir) / "runs");
  const std::string table = writeStreamToTemporary(out, [&](std::ostream& csv) {
    writeResultsCsv(csv, m.swept_keys, m.runs.size(), [&](std::size_t i) {
      const RunSummary s = readRunSummary(dirs[sources[i]], m.runs[i], m.hash);
      return resultRow(m.runs[i], s.text, s.path);
    });
  });
  for (std::size_t i = 0; i < m.runs.size(); ++i) {
    linkRun(fs::path(dirs[sources[i]]) / "runs" / m.runs[i].id,
            fs::path(out_dir) / "runs" / m.runs[i].id);
  }
  if (!fs::exists(fs::path(out_dir) / "experiment.json")) {
    writeFileAtomically((fs::path(out_dir) / "experiment.json").string(), manifestJson(m));
    writeFileAtomically((fs::path(out_dir) / "manifest.csv").string(), manifestCsv(m));
  }
  fs::rename(table, out);
  report.results_path = out;
  return report;
}

}  // namespace slungsim
