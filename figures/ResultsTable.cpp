#include "figures/ResultsTable.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "text/Suggestions.hpp"

namespace slungsim {
namespace {

std::string position(const std::string& source, int line, int col) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(col);
}

/// Parses one quoted field starting at text[i] == '"'; leaves i after the closing quote.
std::string quotedField(const std::string& text, std::size_t& i, int& line, int& col,
                        const std::string& source) {
  const int open_line = line, open_col = col;
  std::string field;
  ++i;
  ++col;
  while (true) {
    if (i >= text.size()) {
      throw std::invalid_argument(position(source, open_line, open_col) +
                                  ": quoted field is never closed");
    }
    const char c = text[i];
    if (c == '"') {
      if (i + 1 < text.size() && text[i + 1] == '"') {  // "" stands for one quote
        field += '"';
        i += 2;
        col += 2;
        continue;
      }
      ++i;
      ++col;
      return field;
    }
    field += c;
    ++i;
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
}

}  // namespace

std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& source) {
  std::vector<CsvRecord> records;
  CsvRecord record{1, {}};
  std::size_t i = 0;
  int line = 1, col = 1;
  while (i < text.size()) {
    std::string field;
    if (text[i] == '"') {
      field = quotedField(text, i, line, col, source);
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
        throw std::invalid_argument(position(source, line, col) +
                                    ": text after a closing quote (a quote inside a quoted "
                                    "field is written \"\")");
      }
    } else {
      while (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
        field += text[i++];
        ++col;
      }
    }
    record.fields.push_back(std::move(field));
    if (i < text.size() && text[i] == ',') {
      ++i;
      ++col;
      if (i == text.size()) record.fields.emplace_back();  // "a," at the very end
      continue;
    }
    if (i < text.size() && text[i] == '\r') ++i;
    if (i < text.size() && text[i] == '\n') ++i;
    records.push_back(std::move(record));
    ++line;
    col = 1;
    record = CsvRecord{line, {}};
  }
  if (!record.fields.empty()) records.push_back(std::move(record));
  return records;
}

std::optional<double> parseNumber(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  const std::string trimmed = text.substr(first, text.find_last_not_of(" \t") - first + 1);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(trimmed.c_str(), &end);
  if (end != trimmed.c_str() + trimmed.size() || errno == ERANGE || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

ResultsTable ResultsTable::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read results table " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return fromText(s.str(), path);
}

ResultsTable ResultsTable::fromText(const std::string& text, const std::string& source) {
  ResultsTable t;
  t.source = source;
  std::vector<CsvRecord> records = parseCsv(text, source);
  std::erase_if(records, [](const CsvRecord& r) {
    return r.fields.size() == 1 && r.fields[0].empty();  // a blank line
  });
  if (records.empty()) {
    throw std::invalid_argument("results table " + source + " is empty (no header row)");
  }
  t.header = std::move(records[0].fields);
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].fields.size() != t.header.size()) {
      throw std::invalid_argument(source + ":" + std::to_string(records[r].line) + ": row has " +
                                  std::to_string(records[r].fields.size()) +
                                  " fields, the header " + std::to_string(t.header.size()));
    }
    t.rows.push_back(std::move(records[r].fields));
    t.row_lines.push_back(records[r].line);
  }
  return t;
}

std::optional<std::size_t> ResultsTable::find(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.begin());
}

std::size_t ResultsTable::column(const std::string& name, const std::string& option) const {
  if (const auto index = find(name)) return *index;
  std::string message = option + " '" + name + "': " + source + " has no such column";
  if (const std::string near = closestMatch(name, header); !near.empty()) {
    message += " (did you mean '" + near + "'?)";
  }
  message += "; columns:";
  for (const std::string& h : header) message += " " + h;
  throw std::invalid_argument(message);
}

}  // namespace slungsim
