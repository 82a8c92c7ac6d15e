#pragma once
// Streams telemetry rows to disk while the run goes, so memory stays bounded for any duration:
// rows go to `<path>.tmp<pid>`; the caller renames the temporary to `path` once the run has ended
// (commitTogether, or commit()). The loop only copies each row's numbers (a few dozen doubles)
// into a block; a worker thread formats full blocks and writes them, so on two cores the text
// costs the simulation nothing (it was a sixth of `slungsim run`'s instructions). Every write is
// checked: a full disk throws std::runtime_error naming the file (at the next write() or at
// finish()), and a writer destroyed before its commit removes its temporary, so nothing
// incomplete ever stands under the final name.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/SimSample.hpp"
#include "engine/Telemetry.hpp"

namespace slungsim {

class TelemetryCsvWriter {
 public:
  /// Creates the temporary and writes the header. Throws std::runtime_error on I/O failure.
  explicit TelemetryCsvWriter(std::string path,
                              std::vector<TelemetryColumn> columns = telemetryColumns());
  ~TelemetryCsvWriter();
  TelemetryCsvWriter(const TelemetryCsvWriter&) = delete;
  TelemetryCsvWriter& operator=(const TelemetryCsvWriter&) = delete;

  void write(const SimSample& sample);
  /// Writes the buffered rows and closes the temporary; afterwards it is complete and may be
  /// renamed. Throws std::runtime_error on I/O failure (and removes the temporary).
  void finish();
  /// finish() and rename to the final path.
  void commit();
  /// After finish(): the caller has renamed the temporary; the destructor leaves it alone.
  void releaseTemporary() { temporary_.clear(); }

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return temporary_; }
  std::int64_t rows() const { return rows_; }
  /// True once a write failed: the file is unusable and is removed on destruction.
  bool failed() const { return failed_; }

 private:
  void handOver();       ///< gives the filled block to the worker (waits while it is busy)
  void formatLoop();     ///< the worker: formats and writes each block handed over
  void abandonWorker();  ///< drops what is handed over, ends and joins the worker
  void stopWorker();     ///< hands over what is left and joins the worker
  void checkWorker();    ///< throws (fail) if the worker's write failed
  [[noreturn]] void fail(const std::string& what, int error_number);

  std::string path_;
  std::string temporary_;
  std::vector<TelemetryColumn> columns_;
  std::vector<double> filling_;  ///< the loop's block: rows x columns values
  std::int64_t rows_ = 0;
  bool failed_ = false;
  int fd_ = -1;
  // Shared with the worker, under mutex_.
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<double> handed_;  ///< the block the worker formats next (empty: none)
  bool stopping_ = false;
  int write_errno_ = 0;  ///< the worker's failed write (0: none)
  std::thread worker_;
};

}  // namespace slungsim
