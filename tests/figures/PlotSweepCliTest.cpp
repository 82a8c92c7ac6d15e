// `slungsim plot-sweep` as a user runs it: a figure and the note on success; exit 2 with the
// available columns and a suggestion for an unknown column, a non-numeric metric or an empty
// table, and no figure then.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli/CliTestSupport.hpp"
#include "figures/SweepTestData.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::runCli;
using testing::TempDir;

class PlotSweepCliTest : public ::testing::Test {
 protected:
  PlotSweepCliTest()
      : dir_("plot-sweep-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    write("results.csv", testing::kSweepResultsCsv);
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_.path / name) << text;
  }
  std::string path(const std::string& name) const { return (dir_.path / name).string(); }
  TempDir dir_;
};

TEST_F(PlotSweepCliTest, GivenAHueWhenPlottedThenAPngAndTheNoteOnLeftOutRuns) {
  const auto r = runCli("plot-sweep " + path("results.csv") +
                        " --x payload.rod_length_m --y stop1_settling_time_s"
                        " --hue controller.gains.k_alpha_m_s_rad -o " +
                        path("fig.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::readFile(path("fig.png")).substr(1, 3), "PNG");
  EXPECT_NE(r.output.find("note: 4 runs left out: 2 not completed (diverged 1, rod_limit_hit 1), "
                          "2 without a value of stop1_settling_time_s"),
            std::string::npos)
      << r.output;
}

TEST_F(PlotSweepCliTest, GivenAHeatmapWhenPlottedThenAPdf) {
  const auto r = runCli("plot-sweep " + path("results.csv") +
                        " --x payload.rod_length_m --y alpha_peak_rad"
                        " --heatmap controller.gains.k_alpha_m_s_rad -o " +
                        path("heat.pdf"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(testing::readFile(path("heat.pdf")).substr(0, 5), "%PDF-");
}

TEST_F(PlotSweepCliTest, GivenAnUnknownXWhenPlottedThenExit2WithColumnsAndSuggestion) {
  const auto r = runCli("plot-sweep " + path("results.csv") +
                        " --x payload.rod_lenght_m --y alpha_peak_rad -o " + path("fig.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--x 'payload.rod_lenght_m'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'payload.rod_length_m'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("columns: id index payload.rod_length_m"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("fig.png")));
}

TEST_F(PlotSweepCliTest, GivenAnUnknownYOrHueWhenPlottedThenExit2NamingTheOption) {
  auto r = runCli("plot-sweep " + path("results.csv") +
                  " --x payload.rod_length_m --y alpha_peak -o " + path("fig.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--y 'alpha_peak'"), std::string::npos) << r.output;
  r = runCli("plot-sweep " + path("results.csv") +
             " --x payload.rod_length_m --y alpha_peak_rad --hue k_alpha_m_s_rad -o " +
             path("fig.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("did you mean 'controller.gains.k_alpha_m_s_rad'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("fig.png")));
}

TEST_F(PlotSweepCliTest, GivenANonNumericYWhenPlottedThenExit2WithTheValue) {
  const auto r =
      runCli("plot-sweep " + path("results.csv") +
             " --x payload.rod_length_m --y wind.gusts.0.amplitude_m_s -o " + path("fig.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("must be a numeric column, got '[4, 0, 0]'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("fig.png")));
}

TEST_F(PlotSweepCliTest, GivenAnEmptyTableWhenPlottedThenExit2) {
  write("header-only.csv", "id,index,x,seed,status,m\n");
  write("empty.csv", "");
  auto r = runCli("plot-sweep " + path("header-only.csv") + " --x x --y m -o " + path("fig.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has no rows"), std::string::npos) << r.output;
  r = runCli("plot-sweep " + path("empty.csv") + " --x x --y m -o " + path("fig.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is empty"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("fig.png")));
}

}  // namespace
}  // namespace slungsim
