#pragma once
// `sweep --output rows`: a sweep that keeps of each run only its results row (ResultRow,
// SweepResults.hpp), one JSON line per run appended by shard K of N to DIR/rows-K-of-N.jsonl,
// so that a 10^6-run experiment makes one file per shard instead of a folder per run.
//   - A row is written with one write(2) of the whole line, as soon as its run is done: a row in
//     the file is a finished run, whatever happens to the process afterwards (Ctrl-C, kill -9).
//   - A last line without its newline is torn (the process died while writing it): readers
//     ignore it, and a resume cuts it off its own file before appending, so the run is made again.
//   - Every line carries the experiment's hash and the run's index and id; a line that is not
//     JSON, another experiment's, or out of range is corrupt (reported, not used).
// `merge` reads every rows-*.jsonl of the folders it is given and writes results.csv in run order,
// byte for byte the table of the same runs kept as folders (resultsCsv).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "studies/SweepResults.hpp"

namespace slungsim {

/// DIR/rows-K-of-N.jsonl
std::string rowsFilePath(const std::string& out_dir, int shard_index, int shard_count);

/// Every rows file in DIR (rows-*.jsonl), sorted by name.
std::vector<std::string> rowsFiles(const std::string& out_dir);

/// One line of a rows file, with its newline.
std::string rowLine(const ResultRow& row, const std::string& experiment_hash);

/// What a rows file holds besides its rows.
struct RowsScan {
  std::uint64_t complete_bytes = 0;  ///< up to and with the last newline
  bool torn = false;                 ///< bytes after the last newline
  std::vector<std::string> corrupt;  ///< "FILE:LINE: reason"
};

/// Reads `path` line by line and calls `visit` with each complete, valid row of this experiment
/// and its line's offset in the file. A missing file holds nothing.
RowsScan scanRowsFile(const std::string& path, const std::string& experiment_hash,
                      std::size_t run_count,
                      const std::function<void(const ResultRow&, std::uint64_t)>& visit);

/// The row on the line at `offset` of `path` (as scanRowsFile found it). Throws
/// std::runtime_error naming the file when it is no longer there.
ResultRow readRowAt(const std::string& path, std::uint64_t offset,
                    const std::string& experiment_hash);

/// Appends rows to one shard's file, one write(2) per row. With `keep` the rows already there
/// stay (a torn last line is cut off); without, the file starts empty.
class RowsAppender {
 public:
  RowsAppender(const std::string& path, bool keep);
  ~RowsAppender();
  RowsAppender(const RowsAppender&) = delete;
  RowsAppender& operator=(const RowsAppender&) = delete;
  /// Throws std::runtime_error naming the file and the OS reason.
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
};

/// `merge` of rows folders (every manifest Rows, one hash): OUT/results.csv when every run has a
/// row, and OUT/experiment.json if OUT has none. `missing` lists at most 20 runs ("run INDEX");
/// `missing_count` counts them all.
MergeReport mergeRowFolders(const std::vector<std::string>& dirs, const SweepManifest& manifest,
                            const std::string& out_dir);

}  // namespace slungsim
