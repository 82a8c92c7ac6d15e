// slungsim compare (studies/RunComparison.hpp): labels from the overrides, the differences to the
// first run, and the three output formats, against summaries written here with numbers chosen so
// that every difference and ratio is exact in binary (0.25 - 0.125, 1.5 / 8 = 0.1875, ...): the
// expected text is written out by hand, not produced by the code under test.

#include "studies/RunComparison.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/CliTestSupport.hpp"
#include "worlds/ScenarioError.hpp"

namespace {

namespace fs = std::filesystem;
using slungsim::ComparedRun;
using slungsim::RunIdentity;
using slungsim::testing::runCli;
using slungsim::testing::shellQuoted;
using slungsim::testing::TempDir;

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

/// Two runs of a k_alpha sweep: both share duration_s=8, they differ in k_alpha.
const char* kSummaryA = R"({
  "scenario": "abrupt-stop", "overrides": ["duration_s=8", "controller.gains.k_alpha=0"],
  "status": "completed", "simulated_time_s": 8,
  "metrics": {"alpha_peak_rad": 0.25, "final_position_m": [1, 0, 2], "tracking_error_rms_m": 0,
              "alpha_settling_time_s": null},
  "warnings": {"rotor_saturation": true}
})";
const char* kSummaryB = R"({
  "scenario": "abrupt-stop", "overrides": ["duration_s=8", "controller.gains.k_alpha=1.5"],
  "status": "diverged", "simulated_time_s": 6.5,
  "metrics": {"alpha_peak_rad": 0.125, "final_position_m": [1, 0.5, 3], "tracking_error_rms_m": 0.01,
              "alpha_settling_time_s": 2.5},
  "warnings": {"rotor_saturation": false}
})";

struct TwoRuns {
  TempDir tmp{"compare"};
  fs::path a = tmp.path / "sweep" / "runs" / "aaaa", b = tmp.path / "sweep" / "runs" / "bbbb";
  TwoRuns() {
    writeFile(a / "summary.json", kSummaryA);
    writeFile(b / "summary.json", kSummaryB);
  }
  slungsim::RunComparison comparison() const {
    return slungsim::compareRuns(
        {slungsim::readComparedRun(a.string()), slungsim::readComparedRun(b.string())});
  }
};

const std::string kA = "controller.gains.k_alpha=0", kB = "controller.gains.k_alpha=1.5";

TEST(RunComparisonTest, CsvHoldsEveryNumberItsDifferenceAndRatioToTheFirstRun) {
  const TwoRuns runs;
  const std::string expected =
      "metric," + kA + "," + kB + ",delta " + kB + ",rel " + kB +
      "\n"
      "status,completed,diverged,,\n"
      "simulated_time_s,8,6.5,-1.5,-0.1875\n"
      "alpha_peak_rad,0.25,0.125,-0.125,-0.5\n"
      "final_position_m_x,1,1,0,0\n"
      "final_position_m_y,0,0.5,0.5,\n"  // relative to 0: none
      "final_position_m_z,2,3,1,0.5\n"
      "tracking_error_rms_m,0,0.01,0.01,\n"
      "alpha_settling_time_s,,2.5,,\n"  // null in the first run: no difference
      "warnings_rotor_saturation,1,0,-1,-1\n";
  EXPECT_EQ(slungsim::comparisonCsv(runs.comparison()), expected);
}

TEST(RunComparisonTest, MarkdownUsesReadableNumbersAndPercentages) {
  const TwoRuns runs;
  const std::string md = slungsim::comparisonMarkdown(runs.comparison());
  EXPECT_EQ(md.substr(0, md.find('\n')),
            "| metric | " + kA + " | " + kB + " | Δ " + kB + " | Δ% " + kB + " |");
  EXPECT_NE(md.find("\n|---|---:|---:|---:|---:|\n"), std::string::npos) << md;
  EXPECT_NE(md.find("\n| status | completed | diverged |  |  |\n"), std::string::npos) << md;
  // -1.5 / 8 = -18.75 % is printed with one decimal: "%+.1f" rounds half to even on the exact
  // binary value -18.75, giving -18.8 (glibc rounds the exact decimal expansion).
  EXPECT_NE(md.find("\n| simulated_time_s | 8 | 6.5 | -1.5 | -18.8% |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("\n| alpha_peak_rad | 0.25 | 0.125 | -0.125 | -50.0% |\n"), std::string::npos)
      << md;
  EXPECT_NE(md.find("\n| alpha_settling_time_s | - | 2.5 | - | - |\n"), std::string::npos) << md;
}

TEST(RunComparisonTest, TerminalTableIsAlignedByDisplayWidth) {
  TempDir tmp("compare-text");
  writeFile(tmp.path / "one" / "summary.json",
            R"({"scenario": "hover", "overrides": ["k=1"], "status": "completed",
                "simulated_time_s": 2, "metrics": {"alpha_peak_rad": 0.5}})");
  writeFile(tmp.path / "two" / "summary.json",
            R"({"scenario": "hover", "overrides": ["k=2"], "status": "completed",
                "simulated_time_s": 2, "metrics": {"alpha_peak_rad": 0.75}})");
  const auto c = slungsim::compareRuns({slungsim::readComparedRun((tmp.path / "one").string()),
                                        slungsim::readComparedRun((tmp.path / "two").string())});
  // Widths: metric column 16 ("simulated_time_s"), "completed" 9, "Δ k=2" 5, "Δ% k=2" 6, two
  // spaces between columns: 16 + 2 + 9 + 2 + 9 + 2 + 5 + 2 + 6 = 53 dashes.
  const std::string expected = "run 1: k=1 (" + (tmp.path / "one").string() +
                               ")\n"
                               "run 2: k=2 (" +
                               (tmp.path / "two").string() +
                               ")\n"
                               "metric                  k=1        k=2  Δ k=2  Δ% k=2\n" +
                               std::string(53, '-') +
                               "\n"
                               "status            completed  completed\n"
                               "simulated_time_s          2          2     +0   +0.0%\n"
                               "alpha_peak_rad          0.5       0.75  +0.25  +50.0%\n";
  EXPECT_EQ(slungsim::comparisonText(c), expected);
}

TEST(RunComparisonTest, LabelsKeepOnlyWhatDiffersAndFallBackToTheFolder) {
  using slungsim::runLabels;
  // Overrides every run shares say nothing.
  EXPECT_EQ(runLabels({{"s/runs/1", "w", {"duration_s=8", "k=0"}},
                       {"s/runs/2", "w", {"duration_s=8", "k=1"}}}),
            (std::vector<std::string>{"k=0", "k=1"}));
  // No overrides (or only shared ones), one scenario: the folder names, trailing '/' or not.
  EXPECT_EQ(runLabels({{"out/with/", "w", {"a=1"}}, {"out/without", "w", {"a=1"}}}),
            (std::vector<std::string>{"with", "without"}));
  // Different scenarios: the scenario, then what differs.
  EXPECT_EQ(runLabels({{"a", "abrupt-stop", {}}, {"b", "abrupt-stop-no-feedback", {"x=1"}}}),
            (std::vector<std::string>{"abrupt-stop", "abrupt-stop-no-feedback, x=1"}));
  // Labels that coincide get their folder.
  EXPECT_EQ(runLabels({{"one", "w", {"x=1"}}, {"two", "w", {"x=1"}}, {"three", "w", {"x=2"}}}),
            (std::vector<std::string>{"x=1 [one]", "x=1 [two]", "x=2"}));
}

TEST(RunComparisonTest, DifferencesAreToTheFirstRun) {
  EXPECT_EQ(slungsim::absoluteDifference(2.0, 3.5), 1.5);
  EXPECT_EQ(slungsim::relativeDifference(-2.0, -3.0), -0.5);  // over |v1|: more negative = -
  EXPECT_FALSE(slungsim::relativeDifference(0.0, 1.0));
  EXPECT_FALSE(slungsim::absoluteDifference(std::nullopt, 1.0));
}

TEST(RunComparisonTest, BadFoldersAreNamed) {
  TempDir tmp("compare-bad");
  EXPECT_THROW(slungsim::readComparedRun((tmp.path / "nope").string()), slungsim::ScenarioError);
  writeFile(tmp.path / "sweep" / "experiment.json", "{}");
  try {
    slungsim::readComparedRun((tmp.path / "sweep").string());
    FAIL() << "a sweep folder is not a run";
  } catch (const slungsim::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep folder; compare its runs"), std::string::npos);
  }
  writeFile(tmp.path / "text" / "summary.json",
            R"({"scenario": "w", "status": "completed", "simulated_time_s": 1,
                "metrics": {"alpha_peak_rad": "big"}})");
  try {
    slungsim::readComparedRun((tmp.path / "text").string());
    FAIL() << "a metric that is text";
  } catch (const slungsim::ScenarioError& e) {
    EXPECT_EQ(e.key(), "metrics.alpha_peak_rad");
  }
  EXPECT_THROW(slungsim::compareRuns({}), std::invalid_argument);
}

TEST(RunComparisonTest, CliPrintsTheTableAndRefusesBadInput) {
  const TwoRuns runs;
  const std::string a = shellQuoted(runs.a), b = shellQuoted(runs.b);
  const auto csv = runCli("compare " + a + " " + b + " --csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_EQ(csv.output, slungsim::comparisonCsv(runs.comparison()));
  const auto text = runCli("compare " + a + " " + b);
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_EQ(text.output.rfind("run 1: " + kA + " (", 0), 0u) << text.output;
  const auto one = runCli("compare " + a);
  EXPECT_EQ(one.exit_code, 2) << one.output;
  EXPECT_NE(one.output.find("at least two"), std::string::npos) << one.output;
  const auto missing = runCli("compare " + a + " " + shellQuoted(runs.tmp.path / "gone"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("gone: no such run folder"), std::string::npos) << missing.output;
  const auto both = runCli("compare " + a + " " + b + " --csv --markdown");
  EXPECT_EQ(both.exit_code, 2) << both.output;
}

}  // namespace
