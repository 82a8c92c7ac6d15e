#pragma once
// A results table (`slungsim sweep`'s results.csv) read with an RFC 4180 parser: fields may be
// quoted, a quoted field may hold commas, line breaks and doubled quotes ("" for one "), lines
// end in LF or CRLF. Columns are looked up by name; an unknown name is an error that lists the
// columns there and the closest one ("did you mean").

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace slungsim {

struct CsvRecord {
  int line = 0;                     ///< 1-based line the record starts on
  std::vector<std::string> fields;  ///< unquoted
};

/// The records of a CSV text. A trailing line break does not start another record. Throws
/// std::invalid_argument naming `source`:line:col for a quote that is never closed or text
/// after a closing quote.
std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& source = "csv");

/// A number if `text` is one in full (leading/trailing spaces allowed), else nothing. Empty
/// text is nothing.
std::optional<double> parseNumber(const std::string& text);

struct ResultsTable {
  std::string source;                          ///< file name, for messages
  std::vector<std::string> header;             ///< column names
  std::vector<std::vector<std::string>> rows;  ///< each exactly header.size() fields
  std::vector<int> row_lines;                  ///< 1-based line where each row starts

  /// Reads and parses `path`; throws std::invalid_argument if it cannot be read, has no header,
  /// or a row's field count differs from the header's (naming path:line). Blank lines are
  /// skipped.
  static ResultsTable read(const std::string& path);
  /// The same from text already in memory.
  static ResultsTable fromText(const std::string& text, const std::string& source);

  /// Index of column `name`, or nothing.
  std::optional<std::size_t> find(const std::string& name) const;
  /// Index of column `name`; throws std::invalid_argument naming `option` (e.g. "--x"), the
  /// columns there and the closest name.
  std::size_t column(const std::string& name, const std::string& option) const;
};

}  // namespace slungsim
