// `slungsim report`: bad input is refused naming the file, exit 2, nothing written; a page holds
// the run's files exactly (telemetry numbers read back to the CSV's doubles, the summary, the
// scenario text); a sweep page holds its table and a view per metric and swept key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ReportTestSupport.hpp"

namespace slungsim::testing {
namespace fs = std::filesystem;
namespace {

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("report-cli");
    run_ = runWorld(dir_->path, "crosswind-hover", "cw", 2.0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
  static fs::path run_;
};
TempDir* ReportCli::dir_ = nullptr;
fs::path ReportCli::run_;

TEST_F(ReportCli, MissingFolderIsBadInputNamingIt) {
  const fs::path page = dir_->path / "missing.html";
  const CliResult r =
      runCli("report " + (dir_->path / "no-such-run").string() + " -o " + page.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir_->path / "no-such-run").string() + ": no such folder"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(page));
}

TEST_F(ReportCli, RunWithoutTelemetryIsBadInputAndLeavesTheOldPage) {
  const fs::path run = dir_->path / "no-telemetry";
  fs::create_directories(run);
  fs::copy_file(run_ / "summary.json", run / "summary.json");
  fs::copy_file(run_ / "scenario.yaml", run / "scenario.yaml");
  const fs::path page = run / "report.html";
  std::ofstream(page) << "the previous page";
  const CliResult r = runCli("report " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((run / "telemetry.csv").string() + ": no such file"), std::string::npos)
      << r.output;
  EXPECT_EQ(readFile(page), "the previous page");
  const std::vector<std::string> files = filesIn(run);  // no temporary left behind
  EXPECT_EQ(files.size(), 3u) << ::testing::PrintToString(files);
}

TEST_F(ReportCli, TruncatedTelemetryIsBadInputNamingFileAndLine) {
  const fs::path run = dir_->path / "truncated";
  fs::create_directories(run);
  for (const char* f : {"summary.json", "scenario.yaml"}) fs::copy_file(run_ / f, run / f);
  const std::string csv = readFile(run_ / "telemetry.csv");
  const std::size_t cut = csv.find('\n', csv.size() / 2) + 5;  // 5 bytes into a row
  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv.substr(0, cut);
  const CliResult r = runCli("report " + run.string() + " -o " + (run / "r.html").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((run / "telemetry.csv").string() + ":"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(run / "r.html"));
}

TEST_F(ReportCli, NeitherRunNorSweepFolderIsBadInput) {
  const fs::path empty = dir_->path / "empty";
  fs::create_directories(empty);
  const CliResult r = runCli("report " + empty.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("neither a run folder (summary.json) nor a sweep folder"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(filesIn(empty).empty());
}

TEST_F(ReportCli, MissingLibrariesNameTheFileAndTheSetupStep) {
  const fs::path web = dir_->path / "web-without-node-modules";
  fs::create_directories(web);
  for (const char* f : {"report.html", "report.js", "replay.js", "sweep.js", "report.css"}) {
    fs::copy_file(fs::path(SLUNGSIM_SOURCE_DIR) / "report/web" / f, web / f);
  }
  const fs::path page = dir_->path / "no-libraries.html";
  const CliResult r = runShell("SLUNGSIM_REPORT_WEB_DIR=" + web.string() + " " + SLUNGSIM_CLI_PATH +
                               " report " + run_.string() + " -o " + page.string() + " 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // an installation problem, not bad input
  EXPECT_NE(r.output.find((web / "node_modules/uplot/dist/uPlot.iife.min.js").string() +
                          ": cannot be read"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("scripts/setup.sh"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(page));
}

TEST_F(ReportCli, PageHoldsTheRunsFilesExactly) {
  const fs::path page = dir_->path / "cw.html";
  const CliResult r = runCli("report " + run_.string() + " -o " + page.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json data = pageData(readFile(page));
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["kind"], "run");
  EXPECT_EQ(data["summary"], nlohmann::json::parse(readFile(run_ / "summary.json")));
  EXPECT_EQ(data["scenario_yaml"], readFile(run_ / "scenario.yaml"));
  EXPECT_EQ(data["scenario_sha256_of_file"], data["summary"]["scenario_sha256"]);
  // Every cell of the CSV, by column: the page's numbers are the same doubles (exact, no
  // tolerance: both sides are shortest round-trip texts of one double).
  const Csv csv = readCsv(run_ / "telemetry.csv");
  const nlohmann::json& tel = data["telemetry"];
  ASSERT_EQ(tel["columns"].size(), csv.header.size());
  ASSERT_EQ(tel["rows"].get<std::size_t>(), csv.rows.size());
  for (std::size_t c = 0; c < csv.header.size(); ++c) {
    ASSERT_EQ(tel["columns"][c]["name"], csv.header[c]);
    for (std::size_t row = 0; row < csv.rows.size(); ++row) {
      ASSERT_EQ(tel["values"][c][row].get<double>(), csv.rows[row][c])
          << csv.header[c] << " row " << row;
    }
  }
  EXPECT_EQ(tel["columns"][1]["group"], "position");
  EXPECT_EQ(tel["columns"][1]["unit"], "m");
  EXPECT_EQ(data["generator"]["three_version"], "0.187.0");  // report/web/package-lock.json
  EXPECT_EQ(data["generator"]["uplot_version"], "1.6.32");
}

TEST_F(ReportCli, LinksOrEmbedsTheRunsVideo) {
  const fs::path run = dir_->path / "with-video";
  fs::create_directories(run);
  for (const char* f : {"summary.json", "scenario.yaml", "telemetry.csv"}) {
    fs::copy_file(run_ / f, run / f);
  }
  std::ofstream(run / "flight.mp4", std::ios::binary) << "Man";  // base64 "TWFu" (RFC 4648)
  ASSERT_EQ(runCli("report " + run.string()).exit_code, 0);
  const nlohmann::json linked = pageData(readFile(run / "report.html"));
  EXPECT_EQ(linked["video"]["src"], "flight.mp4");
  ASSERT_EQ(runCli("report " + run.string() + " --video embed").exit_code, 0);
  const nlohmann::json embedded = pageData(readFile(run / "report.html"));
  EXPECT_EQ(embedded["video"]["src"], "data:video/mp4;base64,TWFu");
  ASSERT_EQ(runCli("report " + run.string() + " --video none").exit_code, 0);
  EXPECT_TRUE(pageData(readFile(run / "report.html"))["video"].is_null());
}

TEST(ReportSweep, PageHoldsTheTableAndAViewPerMetricAndKey) {
  TempDir dir("report-sweep");
  const fs::path sweep = dir.path / "sweep";
  std::string experiment = readFile(std::string(SLUNGSIM_SOURCE_DIR) +
                                    "/studies/experiments/rod-length-vs-k-alpha.yaml");
  const std::size_t at = experiment.find("duration_s: 20");
  ASSERT_NE(at, std::string::npos);
  experiment.replace(at, 14, "duration_s: 2");  // 2 s runs: the table, not the physics
  std::ofstream(dir.path / "rod.yaml") << experiment;
  const CliResult s =
      runCli("sweep " + (dir.path / "rod.yaml").string() + " --out " + sweep.string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const CliResult r = runCli("report " + sweep.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json data = pageData(readFile(sweep / "report.html"));
  EXPECT_EQ(data["kind"], "sweep");
  EXPECT_EQ(data["results"]["rows"].size(), 12u);  // 4 rod lengths x 3 gains
  EXPECT_EQ(data["runs"][0]["link"],
            "runs/" + data["results"]["rows"][0][0].get<std::string>() + "/summary.json");
  // alpha_peak_rad against the rod length, hue k_alpha: 4 x values, 3 lines.
  bool found = false;
  for (const nlohmann::json& v : data["views"]) {
    if (v["y"] == "alpha_peak_rad" && v["x"] == "payload.rod_length_m" &&
        v["hue"] == "controller.gains.k_alpha_m_s_rad") {
      found = true;
      EXPECT_EQ(v["x_values"], nlohmann::json::parse("[0.1, 0.2, 0.4, 0.8]"));
      EXPECT_EQ(v["series"].size(), 3u);
    }
  }
  EXPECT_TRUE(found);
}

TEST(ReportSweep, RunsFlagWritesAPagePerRunAndTheTableLinksThem) {
  TempDir dir("report-sweep-runs");
  std::string experiment = readFile(std::string(SLUNGSIM_SOURCE_DIR) +
                                    "/studies/experiments/rod-length-vs-k-alpha.yaml");
  experiment.replace(experiment.find("duration_s: 20"), 14, "duration_s: 1");
  experiment += "outputs: [summary, telemetry]\n";  // the run pages need telemetry
  std::ofstream(dir.path / "rod.yaml") << experiment;
  const fs::path sweep = dir.path / "sweep";
  ASSERT_EQ(
      runCli("sweep " + (dir.path / "rod.yaml").string() + " --out " + sweep.string()).exit_code,
      0);
  const CliResult r = runCli("report " + sweep.string() + " --runs");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote 12 run pages"), std::string::npos) << r.output;
  const nlohmann::json data = pageData(readFile(sweep / "report.html"));
  ASSERT_EQ(data["runs"].size(), 12u);
  for (const nlohmann::json& run : data["runs"]) {
    const std::string id = run["id"];
    EXPECT_EQ(run["link"], "runs/" + id + "/report.html");
    const nlohmann::json page = pageData(readFile(sweep / "runs" / id / "report.html"));
    EXPECT_EQ(page["kind"], "run") << id;
  }
}

}  // namespace
}  // namespace slungsim::testing
