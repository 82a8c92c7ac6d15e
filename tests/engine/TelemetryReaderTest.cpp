// TelemetryReader, the one reader of telemetry.csv behind `plot` and `render --from`: a file the
// engine wrote reads back to the same doubles, and every kind of corruption is an error naming
// file:line:col and the column, quoting at most kMaxEchoChars of what it found. The files are
// written here with the engine's own writer (appendCsvHeader/appendCsvRow) and then damaged.

#include "engine/TelemetryReader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>

#include "cli/CliTestSupport.hpp"
#include "engine/Telemetry.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using slungsim::testing::readFile;
using slungsim::testing::TempDir;

constexpr double kLogRate_hz = 100.0;

SimSample rowSample(int k) {
  SimSample s;
  s.t_s = k / kLogRate_hz;
  s.body.vehicles.front().p_W = Eigen::Vector3d(1.0 + k, -0.5 * k, 2.0);
  s.body.vehicles.front().v_W = Eigen::Vector3d(0.1 * k, 0.0, -0.25);
  s.vehicles.front().alpha_rad = 0.01 * k;
  s.vehicles.front().command.thrust_N = 6.9;
  return s;
}

/// A run folder: `rows` rows of rowSample(k) (t = 0 .. (rows - 1) / 100 s) and a summary saying
/// `status` at `simulated_s` (by default the last row's t).
struct RunFolder {
  TempDir dir;
  fs::path csv, summary;
  explicit RunFolder(int rows, const std::string& status = "completed", double simulated_s = NAN)
      : dir("telemetry-reader-" + std::to_string(++count())),
        csv(dir.path / "telemetry.csv"),
        summary(dir.path / "summary.json") {
    std::string text;
    appendCsvHeader(text);
    for (int k = 0; k < rows; ++k) appendCsvRow(text, rowSample(k));
    std::ofstream(csv, std::ios::binary) << text;
    writeSummary(status, std::isnan(simulated_s) ? (rows - 1) / kLogRate_hz : simulated_s);
  }
  void writeSummary(const std::string& status, double simulated_s) const {
    std::ofstream(summary) << "{\"status\": \"" << status
                           << "\", \"simulated_time_s\": " << formatNumber(simulated_s)
                           << ", \"rates\": {\"log_hz\": 100}}";
  }
  static int& count() {  // each RunFolder its own folder: several live at once
    static int n = 0;
    return n;
  }
  std::string text() const { return readFile(csv); }
  void write(const std::string& text) const { std::ofstream(csv, std::ios::binary) << text; }

  /// Replaces the cell of `column` on 1-based `line` by `cell`; returns the cell's 1-based byte
  /// column (found here by counting commas in the line).
  std::size_t setCell(int line, const std::string& column, const std::string& cell) const {
    std::string t = text();
    std::size_t begin = 0;
    for (int l = 1; l < line; ++l) begin = t.find('\n', begin) + 1;
    const std::vector<std::string>& names = Telemetry::columns();
    const std::size_t index = std::find(names.begin(), names.end(), column) - names.begin();
    std::size_t at = begin;
    for (std::size_t i = 0; i < index; ++i) at = t.find(',', at) + 1;
    const std::size_t end = t.find_first_of(",\n", at);
    t.replace(at, end - at, cell);
    write(t);
    return at - begin + 1;
  }
};

/// Every row read through a reader with the summary beside the file.
std::vector<std::vector<double>> readAll(const RunFolder& run) {
  TelemetryReader reader(run.csv.string(), runFactsBeside(run.csv.string()));
  std::vector<std::vector<double>> rows;
  for (std::vector<double> v; reader.next(v);) rows.push_back(v);
  return rows;
}

/// The message reading `run` gives ("" if none).
std::string readError(const RunFolder& run) {
  try {
    readAll(run);
  } catch (const TelemetryFileError& e) {
    return e.what();
  }
  return "";
}

void expectMentions(const std::string& message, std::initializer_list<std::string> words) {
  EXPECT_FALSE(message.empty()) << "no error";
  for (const std::string& w : words) {
    EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' in: " << message;
  }
}

TEST(TelemetryReaderTest, TheEnginesRowsReadBackToTheSameDoubles) {
  const RunFolder run(11);
  const auto rows = readAll(run);
  ASSERT_EQ(rows.size(), 11u);
  const std::vector<TelemetryColumn>& table = telemetryColumns();
  for (int k = 0; k < 11; ++k) {
    for (std::size_t c = 0; c < table.size(); ++c) {
      ASSERT_EQ(rows[k][c], table[c].value(rowSample(k))) << table[c].name << " row " << k;
    }
  }
}

TEST(TelemetryReaderTest, ABadCellIsAnErrorAtItsLineAndColumn) {
  struct Case {
    std::string column, cell;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"z", "", {"column 'z': expected a number, got an empty cell"}},
      {"x", "1e400", {"column 'x': '1e400' is out of the range of a double"}},
      {"vx", std::string("1.5\0", 4), {"column 'vx': expected a number, got '1.5\\x00'"}},
      {"alpha", " 0.1", {"column 'alpha': expected a number, got ' 0.1'"}},
      {"alpha", "0.1x", {"column 'alpha': expected a number, got '0.1x'"}},
      {"alpha", "+0.1", {"column 'alpha': expected a number, got '+0.1'"}},
  };
  for (const Case& c : cases) {
    const RunFolder run(3);
    const std::size_t col = run.setCell(3, c.column, c.cell);
    const std::string e = readError(run);
    expectMentions(e, {run.csv.string() + ":3:" + std::to_string(col) + ": "});
    for (const std::string& w : c.words) expectMentions(e, {w});
  }
}

TEST(TelemetryReaderTest, ARowWithAFieldTooManyOrTooFewIsAnError) {
  const RunFolder run(3);
  std::string t = run.text();
  const std::size_t end_of_line_2 = t.find('\n', t.find('\n') + 1);
  run.write(t.substr(0, end_of_line_2) + ",7" + t.substr(end_of_line_2));
  const std::size_t fields = Telemetry::columns().size();
  expectMentions(readError(run), {run.csv.string() + ":2:", std::to_string(fields + 1) +
                                                                " fields, the header has " +
                                                                std::to_string(fields)});
  run.write(t.substr(0, end_of_line_2 - 2) + t.substr(end_of_line_2));  // its last cell cut off
  expectMentions(readError(run), {run.csv.string() + ":2:", "truncated row", "drag_mass_z"});
}

TEST(TelemetryReaderTest, AHeaderWithAColumnTwiceAndAnotherMissingNamesBoth) {
  const RunFolder run(3);
  std::string t = run.text();
  t.replace(t.find(",y,"), 3, ",x,");  // "t,x,x,z,...": x twice, y missing
  run.write(t);
  expectMentions(readError(run), {run.csv.string() + ":1:5: header: ",
                                  "column 'x' twice (fields 2 and 3)", "missing column 'y'"});
  t = run.text();
  t.replace(t.find(",x,x,"), 5, ",x,mass_q,");  // an unknown name
  run.write(t);
  expectMentions(readError(run), {"unknown column 'mass_q'", "missing column 'y'"});
}

TEST(TelemetryReaderTest, NonRegularFilesAreRefusedBeforeTheyAreRead) {
  TempDir dir("telemetry-reader-fifo");
  const fs::path fifo = dir.path / "telemetry.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A reader that opened the FIFO for reading would wait here for a writer, for ever.
  auto error = [](const std::string& path) {
    try {
      TelemetryReader reader(path, std::nullopt);
    } catch (const TelemetryFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  expectMentions(error(fifo.string()), {fifo.string(), "not a regular file (a FIFO)"});
  expectMentions(error("/dev/zero"), {"/dev/zero", "not a regular file (a character device)"});
  expectMentions(error(dir.path.string()), {"not a regular file (a folder)"});
  expectMentions(error((dir.path / "none.csv").string()), {"none.csv: no such file"});
  try {
    readRunFacts(fifo.string());
    FAIL() << "a FIFO summary was read";
  } catch (const TelemetryFileError& e) {
    EXPECT_NE(std::string(e.what()).find("a FIFO"), std::string::npos) << e.what();
  }
}

TEST(TelemetryReaderTest, WhatIsQuotedFromTheFileIsCut) {
  // A 200-character cell: the message quotes its first kMaxEchoChars, then "…"
  const RunFolder run(3);
  run.setCell(2, "z", std::string(200, '7') + "q");
  const std::string e = readError(run);
  std::string quoted = "'";
  quoted.append(TelemetryReader::kMaxEchoChars, '7').append("…'");
  expectMentions(e, {quoted});
  EXPECT_EQ(e.find(std::string(TelemetryReader::kMaxEchoChars + 1, '7')), std::string::npos);
  // A header line of 2 MiB (no line end in it): refused at kMaxLineBytes, nothing of it quoted
  std::string header(2 << 20, 'a');
  run.write(header + "\n0\n");
  const std::string h = readError(run);
  expectMentions(h, {run.csv.string() + ":1: line longer than 1048576 bytes"});
  EXPECT_LT(h.size(), 400u) << h;
  // An unknown column of 200 characters is cut too
  const RunFolder named(2);
  std::string t = named.text();
  t.replace(0, 1, std::string(200, 'n'));  // "t" -> "nnn...n"
  named.write(t);
  const std::string n = readError(named);
  expectMentions(n, {"unknown column '" + std::string(TelemetryReader::kMaxEchoChars, 'n') + "…'",
                     "missing column 't'"});
}

TEST(TelemetryReaderTest, NonFiniteValuesOnlyInTheLastRowsOfADivergedRun) {
  // A completed run with nan in x: a positioned error saying why
  {
    const RunFolder run(4);
    const std::size_t col = run.setCell(3, "x", "nan");
    expectMentions(readError(run), {run.csv.string() + ":3:" + std::to_string(col) +
                                        ": column 'x': 'nan' is not finite",
                                    "says \"completed\""});
  }
  {  // inf in mass_x, and no summary at all
    const RunFolder run(4);
    run.setCell(4, "mass_x", "inf");
    fs::remove(run.summary);
    expectMentions(readError(run), {":4:", "column 'mass_x': 'inf' is not finite",
                                    "no summary.json beside the file"});
  }
  {  // a diverged run: NaN and Inf in its last two rows come back as they were written
    const RunFolder run(5, "diverged", 0.045);
    run.setCell(5, "x", "nan");
    run.setCell(6, "vx", "inf");
    run.setCell(6, "f1", "-inf");
    TelemetryReader reader(run.csv.string(), runFactsBeside(run.csv.string()));
    std::vector<double> v;
    std::vector<bool> finite;
    std::vector<std::vector<double>> rows;
    while (reader.next(v)) {
      rows.push_back(v);
      finite.push_back(reader.rowFinite());
    }
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(finite, (std::vector<bool>{true, true, true, false, false}));
    EXPECT_EQ(reader.finiteRows(), 3);
    EXPECT_TRUE(std::isnan(rows[3][1])) << "x of row 4";
    EXPECT_EQ(rows[4][4], INFINITY) << "vx of row 5";
    EXPECT_EQ(rows[4][22], -INFINITY) << "f1 of row 5";
    EXPECT_EQ(rows[4][1], 1.0 + 4) << "the finite cells of the tail as written";
  }
  {  // ... but a finite row after them is no divergence
    const RunFolder run(5, "diverged", 0.045);
    run.setCell(3, "x", "nan");
    expectMentions(readError(run), {":4: every value finite after the NaN/Inf of line 3"});
  }
  {  // ... and time is never NaN
    const RunFolder run(5, "diverged", 0.045);
    run.setCell(5, "t", "nan");
    expectMentions(readError(run), {":5:1: column 't': time must be finite, got 'nan'"});
  }
}

TEST(TelemetryReaderTest, TimeMustStrictlyIncrease) {
  const RunFolder run(5);
  run.setCell(5, "t", "0.01");  // after 0.02
  expectMentions(readError(run), {run.csv.string() + ":5:1: column 't': 0.01 does not come after "
                                                     "the previous row's 0.02"});
  run.setCell(5, "t", "0.02");  // a repeated time
  expectMentions(readError(run), {":5:1: column 't': 0.02 does not come after"});
}

TEST(TelemetryReaderTest, TheRowsMustReachTheSummarysEnd) {
  // GIVEN rows at t = 0 .. 1 s (101 rows, 100 Hz) and a summary saying 2 s completed
  const RunFolder run(101, "completed", 2.0);
  expectMentions(readError(run), {run.csv.string() + ":102: the rows stop at t = 1, but ",
                                  "says the run (completed) ended at simulated_time_s = 2",
                                  "one log period (0.01 s)"});
  // ... one log period short is a diverged run's last row: accepted
  run.writeSummary("diverged", 1.01);
  EXPECT_EQ(readError(run), "");
  run.writeSummary("diverged", 1.0101);
  expectMentions(readError(run), {"the rows stop at t = 1"});
  // ... rows past the end are from another run
  run.writeSummary("completed", 0.5);
  expectMentions(readError(run), {"the rows go on to t = 1", "simulated_time_s = 0.5"});
  // ... a summary without its simulated time is an error naming the key
  std::ofstream(run.summary) << R"({"status": "completed", "rates": {"log_hz": 100}})";
  expectMentions(readError(run), {"summary.json: missing key 'simulated_time_s'"});
}

}  // namespace
}  // namespace slungsim
