#pragma once
// The one reader of a run's telemetry.csv (the format Telemetry.hpp writes), used by `slungsim
// plot` (figures/TelemetryColumns) and `render --from` (render/FlightLog) alike. It takes
// nothing on trust:
// - the file must be a regular file: a FIFO, device, socket or folder is refused before a byte is
//   read (it is opened O_NONBLOCK and fstat'ed), so nothing blocks;
// - no line may exceed kMaxLineBytes (a real header or row is at most ~17 kB: 647 columns);
// - the header is the column table of the run's payload (telemetryColumns(payload)): every name
//   known, none twice, none missing (the order is free: columns are found by name);
// - every row has exactly the header's fields and ends in '\n'; every cell is one number in
//   full (std::from_chars, nothing before or after it, in the range of a double);
// - every value is finite, except in the final rows of a run whose summary.json says
//   "diverged": from the first row holding a NaN/Inf on, every row must hold one (a diverged
//   state never comes back), and t stays finite. finiteRows() counts the rows before that tail:
//   plot draws them, render --from renders them;
// - t strictly increases;
// - with the run's summary.json: the last row's t lies within one log period (1 / rates.log_hz)
//   before simulated_time_s, never after it (every status: a completed, interrupted, crashed or
//   rod-limit run logs its final state at simulated_time_s; a diverged one stops within a
//   period of it), so telemetry cut short at a line end, or from another run, is caught.
// Errors throw TelemetryFileError, "FILE:LINE:COL: column 'NAME': ..." (FILE:LINE for a whole
// row); text quoted from the file is cut to kMaxEchoChars, with non-printable bytes escaped.
// Memory does not grow with the file: rows are streamed.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/Params.hpp"
#include "engine/RunResult.hpp"

namespace slungsim {

/// A run file that cannot be read as what it claims to be; the message names file:line:col.
class TelemetryFileError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// What a run's summary.json says that its telemetry must agree with.
struct TelemetryRunFacts {
  std::string summary_path;
  std::string status;  ///< "completed", "diverged", ... (RunStatus names)
  double simulated_time_s = 0.0;
  double log_rate_hz = 0.0;
  PayloadKind payload_kind = PayloadKind::Rod;  ///< scene.payload_kind (a rod without it)
  int payload_links = 1;                        ///< scene.payload_links (1 without it)
  bool diverged() const { return status == toString(RunStatus::Diverged); }
};

/// A summary.json is a few kB; more is not a run's summary.
constexpr std::size_t kMaxSummaryBytes = 16 << 20;

/// `path` opened read-only (a descriptor the caller closes), refused unless it is a regular
/// file: a FIFO, device, socket or folder is named and refused before anything is read (opened
/// O_NONBLOCK, then fstat). Throws TelemetryFileError naming the file.
int openRegularFile(const std::string& path);

/// The whole of `path` (a regular file, see openRegularFile, of at most `max_bytes`). Throws
/// TelemetryFileError naming the file.
std::string readRegularFile(const std::string& path, std::size_t max_bytes);

/// status, simulated_time_s, rates.log_hz and scene.payload_kind/payload_links of a summary.json.
/// Throws TelemetryFileError naming the file and the key.
TelemetryRunFacts readRunFacts(const std::string& summary_path);

/// readRunFacts() of the summary.json in the folder of `csv_path`, if that folder has an entry of
/// that name (which must then be a readable summary).
std::optional<TelemetryRunFacts> runFactsBeside(const std::string& csv_path);

/// `text` as quoted in a message: at most kMaxEchoChars bytes, then "…"; bytes outside printable
/// ASCII as \xHH.
std::string echoText(const std::string& text);

class TelemetryReader {
 public:
  static constexpr std::size_t kMaxLineBytes = 1 << 20;
  static constexpr std::size_t kMaxEchoChars = 80;

  /// Opens `csv_path` and checks its header (against `facts`' payload, or without a summary the
  /// payload its link or cable columns show). Throws TelemetryFileError.
  TelemetryReader(std::string csv_path, std::optional<TelemetryRunFacts> facts);
  ~TelemetryReader();
  TelemetryReader(const TelemetryReader&) = delete;
  TelemetryReader& operator=(const TelemetryReader&) = delete;

  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  /// 0-based index of column `name`, if the header has it.
  std::optional<std::size_t> find(const std::string& name) const;

  /// The next row's numbers into `values` (resized to the header's width), checked; false at
  /// the end of the file, after checking the end (rows there at all, the summary's time).
  bool next(std::vector<double>& values);
  /// 1-based line of the row last returned.
  std::int64_t line() const { return line_; }
  /// Whether every value of the row last returned is finite.
  bool rowFinite() const { return row_finite_; }
  /// Rows read so far before the first one holding a NaN/Inf (all rows read, if none did).
  std::int64_t finiteRows() const { return finite_rows_; }
  std::int64_t rows() const { return rows_; }

 private:
  struct Cell;
  struct RowScan;

  bool readLine(bool& terminated);
  void checkHeader();
  /// At the end of the file: rows there at all, the last t against the summary's end time.
  void checkEnd() const;
  /// The current line's cells into `values`, exactly the header's count of them.
  RowScan parseRow(std::vector<double>& values) const;
  /// One cell's number, in full; NaN/Inf only where a diverged run allows it, never in t.
  double parseCell(const Cell& cell) const;
  [[noreturn]] void failCell(const Cell& cell, const char* before, const char* after) const;
  /// t strictly increases, and no finite row follows a non-finite one.
  void checkRowOrder(double t, const RowScan& row) const;
  [[noreturn]] void fail(std::int64_t line, std::size_t col, const std::string& what) const;

  std::string path_;
  std::optional<TelemetryRunFacts> facts_;
  int fd_ = -1;
  std::vector<char> buffer_;
  std::size_t buffer_pos_ = 0, buffer_end_ = 0;
  bool eof_ = false;
  std::string text_;
  std::vector<std::string> header_;
  std::size_t t_index_ = 0;
  std::int64_t line_ = 1, rows_ = 0, finite_rows_ = 0, first_non_finite_line_ = 0;
  bool row_finite_ = true;
  double last_t_s_ = 0.0;
};

}  // namespace slungsim
