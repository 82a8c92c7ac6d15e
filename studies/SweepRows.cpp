#include "studies/SweepRows.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "worlds/ScenarioError.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr std::size_t kMissingListed = 20;

Json pairsJson(const std::vector<std::pair<std::string, std::string>>& pairs) {
  Json a = Json::array();
  for (const auto& [k, v] : pairs) a.push_back(Json::array({k, v}));
  return a;
}

std::vector<std::pair<std::string, std::string>> pairsFrom(const Json& a) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Json& p : a) out.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
  return out;
}

/// The row of one line; throws std::runtime_error with the reason it is not this experiment's.
ResultRow parseRow(const std::string& line, const std::string& hash, std::size_t run_count) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::exception& error) {
    throw std::runtime_error(error.what());
  }
  try {
    if (j.at("hash") != hash) {
      throw std::runtime_error("another experiment's row (hash " + j.at("hash").dump() +
                               ", expected " + hash + ")");
    }
    ResultRow row;
    row.index = j.at("index");
    if (row.index >= run_count) {
      throw std::runtime_error("index " + std::to_string(row.index) + " is not a run of the " +
                               std::to_string(run_count));
    }
    row.id = j.at("id");
    row.values = j.at("values").get<std::vector<std::string>>();
    row.seed = j.at("seed");
    row.status = j.at("status");
    row.simulated_time_s = j.at("simulated_time_s");
    row.cells = pairsFrom(j.at("cells"));
    for (const Json& stop : j.at("stops")) row.stops.push_back(pairsFrom(stop));
    return row;
  } catch (const Json::exception& error) {
    throw std::runtime_error(std::string("not a results row: ") + error.what());
  }
}

/// Open rows files for reading rows in run order (which alternates between shards' files).
class RowReader {
 public:
  RowReader(const std::vector<std::string>& files, const std::string& hash, std::size_t run_count)
      : files_(files), hash_(hash), run_count_(run_count) {}

  ResultRow at(std::uint32_t file, std::uint64_t offset) {
    auto it = open_.find(file);
    if (it == open_.end()) {
      if (open_.size() >= kMaxOpen) open_.clear();
      auto in = std::make_unique<std::ifstream>(files_[file], std::ios::binary);
      if (!*in) throw std::runtime_error("cannot read " + files_[file]);
      it = open_.emplace(file, std::move(in)).first;
    }
    std::ifstream& in = *it->second;
    in.clear();
    in.seekg(static_cast<std::streamoff>(offset));
    std::string line;
    if (!std::getline(in, line) || in.eof()) {
      throw std::runtime_error(files_[file] + " changed while it was merged");
    }
    return parseRow(line, hash_, run_count_);
  }

 private:
  static constexpr std::size_t kMaxOpen = 512;
  const std::vector<std::string>& files_;
  std::string hash_;
  std::size_t run_count_;
  std::map<std::uint32_t, std::unique_ptr<std::ifstream>> open_;
};

/// The rows files of `dirs`, each file once (a folder named twice, or OUT among them).
std::vector<std::string> distinctRowsFiles(const std::vector<std::string>& dirs) {
  std::vector<std::string> files;
  for (const std::string& d : dirs) {
    for (const std::string& f : rowsFiles(d)) {
      std::error_code ec;
      const bool seen = std::any_of(files.begin(), files.end(),
                                    [&](const std::string& g) { return fs::equivalent(f, g, ec); });
      if (!seen) files.push_back(f);
    }
  }
  return files;
}

}  // namespace

std::string rowsFilePath(const std::string& out_dir, int k, int n) {
  return (fs::path(out_dir) / ("rows-" + std::to_string(k) + "-of-" + std::to_string(n) + ".jsonl"))
      .string();
}

std::vector<std::string> rowsFiles(const std::string& out_dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind("rows-", 0) == 0 && name.size() > 6 &&
        name.compare(name.size() - 6, 6, ".jsonl") == 0) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string rowLine(const ResultRow& row, const std::string& hash) {
  Json j;
  j["hash"] = hash;
  j["index"] = row.index;
  j["id"] = row.id;
  j["values"] = row.values;
  j["seed"] = row.seed;
  j["status"] = row.status;
  j["simulated_time_s"] = row.simulated_time_s;
  j["cells"] = pairsJson(row.cells);
  Json stops = Json::array();
  for (const auto& stop : row.stops) stops.push_back(pairsJson(stop));
  j["stops"] = stops;
  return j.dump() + "\n";  // dump escapes newlines in strings: one line
}

RowsScan scanRowsFile(const std::string& path, const std::string& hash, std::size_t run_count,
                      const std::function<void(const ResultRow&, std::uint64_t)>& visit) {
  RowsScan scan;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uint64_t offset = 0;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (in.eof()) {  // no newline after it: the process died while writing it
      scan.torn = !line.empty();
      break;
    }
    try {
      visit(parseRow(line, hash, run_count), offset);
    } catch (const std::runtime_error& error) {
      scan.corrupt.push_back(path + ":" + std::to_string(number) + ": " + error.what());
    }
    offset += line.size() + 1;
  }
  scan.complete_bytes = offset;
  return scan;
}

ResultRow readRowAt(const std::string& path, std::uint64_t offset, const std::string& hash) {
  const std::vector<std::string> files{path};
  return RowReader(files, hash, SIZE_MAX).at(0, offset);
}

RowsAppender::RowsAppender(const std::string& path, bool keep) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  // One writer per shard's file: a second process of the same shard would interleave rows.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw std::runtime_error(path + " is being written by another sweep of the same shard");
  }
  std::uint64_t keep_bytes = 0;
  if (keep) {
    const RowsScan scan = scanRowsFile(path, "", 0, [](const ResultRow&, std::uint64_t) {});
    keep_bytes = scan.complete_bytes;  // a torn last line is cut off: its run is made again
  }
  if (::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot truncate " + path + ": " + why);
  }
}

RowsAppender::~RowsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void RowsAppender::append(const std::string& line) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

MergeReport mergeRowFolders(const std::vector<std::string>& dirs, const SweepManifest& m,
                            const std::string& out_dir) {
  MergeReport report;
  const std::vector<std::string> files = distinctRowsFiles(dirs);
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> source(m.run_count, kNone);  // file of each run's row
  std::vector<std::uint64_t> offset(m.run_count, 0);
  for (std::uint32_t f = 0; f < files.size(); ++f) {
    const RowsScan scan =
        scanRowsFile(files[f], m.hash, m.run_count, [&](const ResultRow& row, std::uint64_t at) {
          if (source[row.index] != kNone) {
            report.duplicated.push_back(row.id);
            return;
          }
          source[row.index] = f;
          offset[row.index] = at;
        });
    report.corrupt.insert(report.corrupt.end(), scan.corrupt.begin(), scan.corrupt.end());
    if (scan.torn) {
      report.torn.push_back(files[f] +
                            ": the last line is incomplete (ignored; --resume makes "
                            "its run again)");
    }
  }
  for (std::size_t i = 0; i < m.run_count; ++i) {
    if (source[i] != kNone) {
      ++report.complete;
      continue;
    }
    if (report.missing_count++ < kMissingListed)
      report.missing.push_back("run " + std::to_string(i));
  }
  if (report.missing_count > 0) return report;
  fs::create_directories(out_dir);
  RowReader reader(files, m.hash, m.run_count);
  const std::string out = (fs::path(out_dir) / "results.csv").string();
  writeStreamAtomically(out, [&](std::ostream& csv) {
    writeResultsCsv(csv, m.swept_keys, m.run_count,
                    [&](std::size_t i) { return reader.at(source[i], offset[i]); });
  });
  if (!fs::exists(fs::path(out_dir) / "experiment.json")) {
    writeStreamAtomically((fs::path(out_dir) / "experiment.json").string(),
                          [&](std::ostream& o) { o << manifestJson(m); });
  }
  report.results_path = out;
  return report;
}

}  // namespace slungsim
