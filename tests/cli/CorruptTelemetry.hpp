#pragma once
// Damaged copies of a real run folder for the CLI tests of the telemetry readers (`plot` in
// tests/figures/PlotTelemetryCliTest.cpp, `render --from` in tests/cli/ReplayTelemetryCliTest.cpp):
// the cases of issue 17 item 6, each with the words its error must name (file:line:col and the
// column, the positions found here by counting commas in the file's own text).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"

namespace slungsim::testing {

/// The 1-based line `line` of `text` (without its '\n') starts at the returned offset.
inline std::size_t lineStart(const std::string& text, int line) {
  std::size_t at = 0;
  for (int l = 1; l < line; ++l) at = text.find('\n', at) + 1;
  return at;
}

/// Replaces the cell of `column` (looked up in the header) on 1-based `line` by `cell`; returns
/// the cell's 1-based byte column.
inline std::size_t setCell(std::string& text, int line, const std::string& column,
                           const std::string& cell) {
  const std::string header = text.substr(0, text.find('\n'));
  std::size_t index = 0;
  for (std::size_t at = 0, i = 0;; ++i) {
    const std::size_t comma = std::min(header.find(',', at), header.size());
    if (header.substr(at, comma - at) == column) {
      index = i;
      break;
    }
    at = comma + 1;
  }
  const std::size_t begin = lineStart(text, line);
  std::size_t at = begin;
  for (std::size_t i = 0; i < index; ++i) at = text.find(',', at) + 1;
  text.replace(at, text.find_first_of(",\n", at) - at, cell);
  return at - begin + 1;
}

/// One way to damage a run folder: `apply` rewrites RUN/telemetry.csv (given its original text)
/// and returns the words the error must contain.
struct Corruption {
  std::string name;
  std::function<std::vector<std::string>(const std::filesystem::path& run, std::string csv)> apply;
};

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// A cell `cell` in `column` on line 8.
inline Corruption badCell(const std::string& name, const std::string& column,
                          const std::string& cell, const std::string& complaint) {
  return {name, [=](const std::filesystem::path& run, std::string csv) {
            const std::size_t col = setCell(csv, 8, column, cell);
            writeText(run / "telemetry.csv", csv);
            return std::vector<std::string>{"telemetry.csv:8:" + std::to_string(col) +
                                            ": column '" + column + "': " + complaint};
          }};
}

/// The corruptions of a completed run of at least 12 rows that ended at `end_s` (as its
/// summary.json writes simulated_time_s).
inline std::vector<Corruption> corruptions(const std::string& end_s) {
  std::vector<Corruption> out = {
      badCell("an empty cell", "z", "", "expected a number, got an empty cell"),
      badCell("1e400", "x", "1e400", "'1e400' is out of the range of a double"),
      badCell("a NUL in a cell", "vz", std::string("0\0", 2), "expected a number, got '0\\x00'"),
      {"a field too many",
       [](const std::filesystem::path& run, std::string csv) {
         const std::size_t end = csv.find('\n', lineStart(csv, 6));
         csv.insert(end, ",0");
         writeText(run / "telemetry.csv", csv);
         return std::vector<std::string>{"telemetry.csv:6:", "48 fields, the header has 47"};
       }},
      {"a column twice and another missing",
       [](const std::filesystem::path& run, std::string csv) {
         csv.replace(csv.find(",y,"), 3, ",x,");  // t,x,x,z,...
         writeText(run / "telemetry.csv", csv);
         return std::vector<std::string>{
             "telemetry.csv:1:5: header: column 'x' twice (fields 2 "
             "and 3)",
             "missing column 'y'"};
       }},
      {"a 2 MiB header",
       [](const std::filesystem::path& run, std::string csv) {
         writeText(run / "telemetry.csv", std::string(2 << 20, 'h') + csv.substr(csv.find('\n')));
         return std::vector<std::string>{"telemetry.csv:1: line longer than 1048576 bytes"};
       }},
      {"rows that end early",
       [end_s](const std::filesystem::path& run, std::string csv) {
         writeText(run / "telemetry.csv", csv.substr(0, lineStart(csv, 11)));  // rows 2..10
         return std::vector<std::string>{"telemetry.csv:10: the rows stop at t = ",
                                         "simulated_time_s = " + end_s};
       }},
      {"time going backwards",
       [](const std::filesystem::path& run, std::string csv) {
         const std::size_t a = lineStart(csv, 8);
         const std::string t8 = csv.substr(a, csv.find(',', a) - a);
         setCell(csv, 10, "t", t8);
         writeText(run / "telemetry.csv", csv);
         return std::vector<std::string>{"telemetry.csv:10:1: column 't': " + t8 +
                                         " does not come after"};
       }},
  };
  for (const char* column : {"x", "z", "yaw", "f1", "wind_x", "alpha"}) {
    out.push_back(badCell(std::string("nan in ") + column, column, "nan", "'nan' is not finite"));
  }
  out.push_back(badCell("inf in mass_x", "mass_x", "inf", "'inf' is not finite"));
  return out;
}

/// simulated_time_s as RUN/summary.json writes it.
inline std::string simulatedTimeText(const std::filesystem::path& run) {
  const std::string summary = readFile(run / "summary.json");
  const std::size_t at = summary.find("\"simulated_time_s\": ") + 20;
  return summary.substr(at, summary.find_first_of(",\n", at) - at);
}

/// A copy of the run folder `from` at `to` (replaced).
inline void copyRun(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::filesystem::remove_all(to);
  std::filesystem::create_directories(to);
  for (const char* f : {"telemetry.csv", "summary.json"}) {
    std::filesystem::copy_file(from / f, to / f);
  }
}

/// Makes the run folder `run` a diverged run whose last `rows` rows hold NaN in x.
inline void makeDiverged(const std::filesystem::path& run, int rows) {
  std::string summary = readFile(run / "summary.json");
  summary.replace(summary.find("\"status\": \"completed\""), 21, "\"status\": \"diverged\"");
  writeText(run / "summary.json", summary);
  std::string csv = readFile(run / "telemetry.csv");
  const int lines = static_cast<int>(std::count(csv.begin(), csv.end(), '\n'));
  for (int l = lines - rows + 1; l <= lines; ++l) setCell(csv, l, "x", "nan");
  writeText(run / "telemetry.csv", csv);
}

}  // namespace slungsim::testing
