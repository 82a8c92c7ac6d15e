#include "engine/TelemetryReader.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>

#include "engine/SlungPayload.hpp"
#include "engine/Telemetry.hpp"

namespace slungsim {

namespace {

// The times in the CSV and simulated_time_s in the summary are the same doubles (tick * dt),
// both written in shortest round-trip form, so they compare exactly; the slack only absorbs the
// rounding of the log period 1 / log_hz computed here (relative 1e-16 of a period).
constexpr double kTimeSlack_s = 1e-9;
constexpr std::size_t kMaxListed = 8;  // names listed per kind of header problem

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

/// "WHAT column 'a'", or "WHAT column 'a' and 3 more ('b', 'c', 'd')": at most kMaxListed more
/// names, each echoed.
std::string listNames(const std::string& what, const std::vector<std::string>& names) {
  std::string out = what + " column '" + echoText(names.front()) + "'";
  if (names.size() == 1) return out;
  out += " and " + std::to_string(names.size() - 1) + " more (";
  for (std::size_t i = 1; i < names.size() && i <= kMaxListed; ++i) {
    out += (i > 1 ? ", '" : "'") + echoText(names[i]) + "'";
  }
  return out + (names.size() > kMaxListed + 1 ? ", …)" : ")");
}

/// The comma-separated names of `text` appended to `names`; the 1-based byte column of each.
std::vector<std::size_t> splitNames(const std::string& text, std::vector<std::string>& names) {
  std::vector<std::size_t> cols;
  for (std::size_t start = 0;;) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    names.push_back(text.substr(start, comma - start));
    cols.push_back(start + 1);
    if (comma == text.size()) break;
    start = comma + 1;
  }
  return cols;
}

/// The payload a run's summary names.
PayloadParams payloadOfFacts(const TelemetryRunFacts& facts) {
  PayloadParams payload;
  payload.kind = facts.payload_kind;
  if (payload.kind == PayloadKind::Chain) payload.chain.resize(facts.payload_links);
  return payload;
}

/// Without a summary: the payload a header's own columns show (link columns: a chain of that
/// many links; cable columns: a cable; neither: a rod).
PayloadParams payloadOfHeader(const std::vector<std::string>& header) {
  PayloadParams payload;
  int links = 0;
  for (const std::string& h : header) links = std::max(links, linkColumnIndex(h));
  if (links > 0 && links <= SlungPayload::kMaxChainLinks) {
    payload.kind = PayloadKind::Chain;
    payload.chain.resize(links);
  } else if (std::any_of(header.begin(), header.end(), [](const std::string& h) {
               const TelemetryColumnSpec* spec = findTelemetryColumn(h);
               return spec && spec->group == TelemetryGroup::Cable;
             })) {
    payload.kind = PayloadKind::Cable;
  }
  return payload;
}

/// How a header differs from its column table.
struct HeaderProblems {
  std::vector<std::string> twice;  ///< one message per repeated name
  std::vector<std::string> unknown, missing;
  std::size_t first_col = 0;  ///< 1-based byte column of the first repeated or unknown name
  bool none() const { return twice.empty() && unknown.empty() && missing.empty(); }
};

HeaderProblems compareHeader(const std::vector<std::string>& header,
                             const std::vector<std::size_t>& cols,
                             const std::vector<TelemetryColumn>& table) {
  std::map<std::string, std::size_t> expected, seen;  // name -> 1-based field number
  for (std::size_t i = 0; i < table.size(); ++i) expected.emplace(table[i].name, i + 1);
  HeaderProblems problems;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    const auto [it, fresh] = seen.emplace(h, i + 1);
    if (!fresh) {
      problems.twice.push_back("column '" + echoText(h) + "' twice (fields " +
                               std::to_string(it->second) + " and " + std::to_string(i + 1) + ")");
    } else if (!expected.count(h)) {
      problems.unknown.push_back(h);
    } else {
      continue;
    }
    if (!problems.first_col) problems.first_col = cols[i];
  }
  for (const TelemetryColumn& c : table) {
    if (!seen.count(c.name)) problems.missing.push_back(c.name);
  }
  return problems;
}

/// "header: PROBLEM; PROBLEM (the telemetry of a RUN has N columns, each once[: SUMMARY says
/// so])".
std::string headerMessage(const HeaderProblems& problems, const PayloadParams& payload,
                          std::size_t columns, const std::optional<TelemetryRunFacts>& facts) {
  std::string what = "header: ";
  auto part = [&](const std::string& text) { what += (what.size() > 8 ? "; " : "") + text; };
  for (std::size_t i = 0; i < problems.twice.size() && i < kMaxListed; ++i) {
    part(problems.twice[i]);
  }
  if (!problems.unknown.empty()) part(listNames("unknown", problems.unknown));
  if (!problems.missing.empty()) part(listNames("missing", problems.missing));
  const std::string payload_text =
      payload.kind == PayloadKind::Chain
          ? "chain run with " + std::to_string(payload.chain.size()) + " links"
          : std::string(payloadKindName(payload.kind)) + " run";
  what += " (the telemetry of a " + payload_text + " has " + std::to_string(columns) +
          " columns, each once" + (facts ? ": " + facts->summary_path + " says so" : "") + ")";
  return what;
}

}  // namespace

TelemetryReader::TelemetryReader(std::string csv_path, std::optional<TelemetryRunFacts> facts)
    : path_(std::move(csv_path)), facts_(std::move(facts)) {
  fd_ = openRegularFile(path_);
  buffer_.resize(1 << 16);
  line_ = 0;
  bool terminated = false;
  if (!readLine(terminated) || text_.empty()) {
    throw TelemetryFileError(path_ + ": empty file (no header row)");
  }
  if (!terminated) fail(1, 0, "truncated: the header row has no line end");
  checkHeader();
}

TelemetryReader::~TelemetryReader() {
  if (fd_ >= 0) ::close(fd_);
}

void TelemetryReader::fail(std::int64_t line, std::size_t col, const std::string& what) const {
  std::string where = path_;
  if (line > 0) where += ":" + std::to_string(line);
  if (line > 0 && col > 0) where += ":" + std::to_string(col);
  throw TelemetryFileError(where + ": " + what);
}

bool TelemetryReader::readLine(bool& terminated) {
  text_.clear();
  while (true) {
    if (buffer_pos_ == buffer_end_) {
      if (eof_) {
        terminated = false;
        if (text_.empty()) return false;
        ++line_;
        return true;
      }
      const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail(line_ + 1, 0, std::string("cannot read: ") + std::strerror(errno));
      eof_ = n == 0;
      buffer_pos_ = 0;
      buffer_end_ = static_cast<std::size_t>(n);
      continue;
    }
    const char* begin = buffer_.data() + buffer_pos_;
    const std::size_t available = buffer_end_ - buffer_pos_;
    const char* newline = static_cast<const char*>(std::memchr(begin, '\n', available));
    const std::size_t take = newline ? static_cast<std::size_t>(newline - begin) : available;
    if (text_.size() + take > kMaxLineBytes) {
      fail(line_ + 1, 0,
           "line longer than " + std::to_string(kMaxLineBytes) +
               " bytes (a telemetry header or row is at most ~17 kB): not a telemetry file");
    }
    text_.append(begin, take);
    buffer_pos_ += take;
    if (newline) {
      ++buffer_pos_;
      ++line_;
      terminated = true;
      if (!text_.empty() && text_.back() == '\r') text_.pop_back();
      return true;
    }
  }
}

void TelemetryReader::checkHeader() {
  const std::vector<std::size_t> cols = splitNames(text_, header_);
  const PayloadParams payload = facts_ ? payloadOfFacts(*facts_) : payloadOfHeader(header_);
  const std::vector<TelemetryColumn> table = telemetryColumns(payload);
  const HeaderProblems problems = compareHeader(header_, cols, table);
  if (problems.none()) {
    t_index_ = *find(std::string(telemetryColumnName("t")));
    return;
  }
  fail(1, problems.first_col ? problems.first_col : 1,
       headerMessage(problems, payload, table.size(), facts_));
}

std::optional<std::size_t> TelemetryReader::find(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header_.begin());
}

/// One cell of the current row: its 0-based field, its 1-based byte column and its text.
struct TelemetryReader::Cell {
  std::size_t field, col;
  const char* first;
  const char* last;
};

/// What parsing a row found beyond its numbers.
struct TelemetryReader::RowScan {
  bool non_finite = false;  ///< a cell holds a NaN/Inf
  std::size_t t_col = 1;    ///< 1-based byte column of the time cell
};

bool TelemetryReader::next(std::vector<double>& values) {
  bool terminated = false;
  if (!readLine(terminated)) {
    checkEnd();
    return false;
  }
  if (!terminated)
    fail(line_, 0, "truncated: the last row has no line end (the file was cut short)");
  const RowScan row = parseRow(values);
  const double t = values[t_index_];
  checkRowOrder(t, row);
  if (row.non_finite && first_non_finite_line_ == 0) first_non_finite_line_ = line_;
  if (first_non_finite_line_ == 0) ++finite_rows_;
  row_finite_ = !row.non_finite;
  last_t_s_ = t;
  ++rows_;
  return true;
}

void TelemetryReader::checkEnd() const {
  if (rows_ == 0) fail(0, 0, "no rows after the header");
  if (!facts_) return;
  const double end_s = facts_->simulated_time_s, period_s = 1.0 / facts_->log_rate_hz;
  const std::string says = ", but " + facts_->summary_path + " says the run (" + facts_->status +
                           ") ended at simulated_time_s = " + fmt(end_s);
  if (last_t_s_ > end_s + kTimeSlack_s) {
    fail(line_, 0, "the rows go on to t = " + fmt(last_t_s_) + says + ": from another run?");
  }
  if (last_t_s_ < end_s - period_s - kTimeSlack_s) {
    fail(line_, 0,
         "the rows stop at t = " + fmt(last_t_s_) + says + ", more than one log period (" +
             fmt(period_s) + " s) later: the file was cut short (or is from another run)");
  }
}

TelemetryReader::RowScan TelemetryReader::parseRow(std::vector<double>& values) const {
  const std::size_t n = header_.size();
  values.assign(n, 0.0);
  RowScan row;
  std::size_t field = 0, start = 0;
  while (true) {
    const std::size_t comma = std::min(text_.find(',', start), text_.size());
    if (field >= n) {
      const std::size_t fields = 1 + std::count(text_.begin(), text_.end(), ',');
      fail(line_, start + 1,
           std::to_string(fields) + " fields, the header has " + std::to_string(n));
    }
    const Cell cell{field, start + 1, text_.data() + start, text_.data() + comma};
    values[field] = parseCell(cell);
    if (field == t_index_) row.t_col = cell.col;
    if (!std::isfinite(values[field])) row.non_finite = true;
    ++field;
    if (comma == text_.size()) break;
    start = comma + 1;
  }
  if (field != n) {
    fail(line_, 0,
         "truncated row: " + std::to_string(field) + " of " + std::to_string(n) +
             " fields (column '" + header_[field] + "' is missing)");
  }
  return row;
}

double TelemetryReader::parseCell(const Cell& cell) const {
  if (cell.first == cell.last) failCell(cell, "expected a number, got an empty cell", "");
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(cell.first, cell.last, v);
  if (ec == std::errc::result_out_of_range) failCell(cell, "", " is out of the range of a double");
  if (ec != std::errc() || ptr != cell.last) failCell(cell, "expected a number, got ", "");
  if (!std::isfinite(v)) {
    if (cell.field == t_index_) failCell(cell, "time must be finite, got ", "");
    if (!facts_ || !facts_->diverged()) {
      const std::string why =
          " is not finite: NaN/Inf are accepted only in the last rows of a run whose "
          "summary.json says \"diverged\" (" +
          (facts_ ? facts_->summary_path + " says \"" + echoText(facts_->status) + "\""
                  : std::string("there is no summary.json beside the file")) +
          ")";
      failCell(cell, "", why.c_str());
    }
  }
  return v;
}

void TelemetryReader::failCell(const Cell& cell, const char* before, const char* after) const {
  // Messages are built only on the way out: parseCell runs for every cell of the file.
  std::string what = "column '";
  what += header_[cell.field];
  what += "': ";
  what += before;
  if (cell.first != cell.last) {
    what += '\'';
    what += echoText(std::string(cell.first, cell.last));
    what += '\'';
  }
  what += after;
  fail(line_, cell.col, what);
}

void TelemetryReader::checkRowOrder(double t, const RowScan& row) const {
  if (rows_ > 0 && !(t > last_t_s_)) {
    fail(line_, row.t_col,
         "column 't': " + fmt(t) + " does not come after the previous row's " + fmt(last_t_s_) +
             " (time must strictly increase)");
  }
  if (!row.non_finite && first_non_finite_line_ > 0) {
    fail(line_, 0,
         "every value finite after the NaN/Inf of line " + std::to_string(first_non_finite_line_) +
             ": a diverged run's non-finite values are its last rows (a diverged state never "
             "comes back)");
  }
}

}  // namespace slungsim
