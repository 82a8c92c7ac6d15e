#pragma once
// Streams telemetry rows to disk while the run goes, so memory stays bounded for any duration:
// rows go to `<path>.tmp<pid>` through a 64 KiB buffer; the caller renames the temporary to
// `path` once the run has ended (commitTogether, or commit()). Every write is checked: a full
// disk throws std::runtime_error naming the file, and a writer destroyed before its commit
// removes its temporary, so nothing incomplete ever stands under the final name.

#include <cstdint>
#include <string>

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
  void flushBuffer();
  [[noreturn]] void fail(const std::string& what);

  std::string path_;
  std::string temporary_;
  std::vector<TelemetryColumn> columns_;
  std::string buffer_;
  int fd_ = -1;
  std::int64_t rows_ = 0;
  bool failed_ = false;
};

}  // namespace slungsim
