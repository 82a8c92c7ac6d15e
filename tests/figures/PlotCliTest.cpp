// `slungsim plot` as a user runs it: any panels of real runs, a time window, and usage errors
// (exit 2, no figure) for an unknown panel name or a bad window.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/CliTestSupport.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::runCli;
using testing::TempDir;

class PlotCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("plot-cli");
    for (const char* world : {"crosswind-hover", "abrupt-stop"}) {
      const auto r = runCli(std::string("run ") + world + " --set duration_s=17 --out " +
                            (dir_->path / world).string());
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string run(const char* world) { return (dir_->path / world).string(); }
  static std::string figure(const char* name) { return (dir_->path / name).string(); }
  static TempDir* dir_;
};
TempDir* PlotCliTest::dir_ = nullptr;

TEST_F(PlotCliTest, GivenTwoRunsWhenPlottedWithDefaultsThenAFigure) {
  const auto r = runCli("plot " + run("crosswind-hover") + " " + run("abrupt-stop") + " -o " +
                        figure("default.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(figure("default.png")));
}

TEST_F(PlotCliTest, GivenGroupsColumnsAndAWindowWhenPlottedThenAFigure) {
  const auto r = runCli("plot " + run("abrupt-stop") +
                        " --panels swing,rotors,vx_ref --panels wind --from 14 --to 17 -o " +
                        figure("window.svg"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(figure("window.svg")));
}

TEST_F(PlotCliTest, GivenAnUnknownPanelThenUsageErrorWithASuggestionAndNoFigure) {
  const auto r =
      runCli("plot " + run("abrupt-stop") + " --panels swnig,alpha -o " + figure("bad.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--panels 'swnig': no such panel group or telemetry column; did you "
                          "mean 'swing'?"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(figure("bad.png")));
}

TEST_F(PlotCliTest, GivenABadTimeWindowThenUsageErrorAndNoFigure) {
  for (const char* window :
       {"--from 5 --to 2", "--from 3 --to 3", "--from nan", "--to inf", "--from 40 --to 50"}) {
    const auto r =
        runCli("plot " + run("abrupt-stop") + " " + window + " -o " + figure("window-bad.png"));
    EXPECT_EQ(r.exit_code, 2) << window << ": " << r.output;
    EXPECT_NE(r.output.find("error: "), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(figure("window-bad.png"))) << window;
  }
  const auto r = runCli("plot " + run("abrupt-stop") + " --from 5 --to 2 -o " + figure("x.png"));
  EXPECT_NE(r.output.find("--from must be earlier than --to"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace slungsim
