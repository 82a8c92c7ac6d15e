#pragma once
// What the report tests share: a run folder made by the real CLI, the page's embedded JSON read
// back, and a telemetry.csv parsed independently of the code under test (strtod per cell).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"

namespace slungsim::testing {

/// `slungsim run` of shipped world `world` for `duration_s` into DIR/NAME; fails the test if
/// the run fails.
inline std::filesystem::path runWorld(const std::filesystem::path& dir, const std::string& world,
                                      const std::string& name, double duration_s) {
  const std::filesystem::path out = dir / name;
  const CliResult r =
      runCli("run " + std::string(SLUNGSIM_SOURCE_DIR) + "/worlds/" + world +
             ".yaml --set duration_s=" + std::to_string(duration_s) + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

/// The JSON in the page's <script type="application/json" id="report-data">.
inline nlohmann::json pageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) return nullptr;
  const std::size_t start = from + open.size();
  const std::size_t end = html.find("</script>", start);
  return nlohmann::json::parse(html.substr(start, end - start));
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};

/// A telemetry.csv as plain numbers (strtod reads the shortest round-trip text exactly).
inline Csv readCsv(const std::filesystem::path& path) {
  Csv csv;
  std::istringstream in(readFile(path));
  std::string line;
  std::getline(in, line);
  std::istringstream head(line);
  for (std::string cell; std::getline(head, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      row.push_back(std::strtod(cell.c_str(), nullptr));
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

/// Names of the files in `dir` (temporaries included).
inline std::vector<std::string> filesIn(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  return names;
}

}  // namespace slungsim::testing
