// `slungsim plot` as a user runs it: any panels of real runs, a time window, legends, and usage
// errors (exit 2, no figure) for an unknown panel name or a bad window. What the figure shows is
// read from the gnuplot script it was drawn from: a stand-in gnuplot ($SLUNGSIM_GNUPLOT) keeps a
// copy of the script and hands it to the real one.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"
#include "cli/CorruptTelemetry.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::runCli;
using testing::runShell;
using testing::shellQuoted;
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

  /// `slungsim plot ARGS` through the stand-in gnuplot; the script it drew from is then in
  /// script().
  static testing::CliResult plotKeepingTheScript(const std::string& args) {
    const fs::path fake = dir_->path / "keep-gnuplot";
    testing::writeText(fake, "#!/bin/sh\ncp \"$1\" " + shellQuoted(dir_->path / "script.gp") +
                                 "\nexec gnuplot \"$1\"\n");
    fs::permissions(fake, fs::perms::owner_all);
    fs::remove(dir_->path / "script.gp");
    return runShell("SLUNGSIM_GNUPLOT=" + shellQuoted(fake) + " " + std::string(SLUNGSIM_CLI_PATH) +
                    " plot " + args + " 2>&1");
  }
  static std::string script() { return readFile(dir_->path / "script.gp"); }

  /// The ylabels of the script's panels, in order (of the first column of panels).
  static std::vector<std::string> ylabels(const std::string& s) {
    std::vector<std::string> out;
    for (std::size_t at = 0; (at = s.find("set ylabel '", at)) != std::string::npos;) {
      at += 12;
      out.push_back(s.substr(at, s.find('\'', at) - at));
    }
    return out;
  }
  /// The t column of datablock $run<i>.
  static std::vector<double> times(const std::string& s, int i) {
    const std::string name = "$run" + std::to_string(i) + " << EOD\n";
    std::istringstream in(s.substr(s.find(name) + name.size()));
    std::vector<double> t;
    for (std::string line; std::getline(in, line) && line != "EOD";) t.push_back(std::stod(line));
    return t;
  }
  static TempDir* dir_;
};
TempDir* PlotCliTest::dir_ = nullptr;

TEST_F(PlotCliTest, GivenTwoRunsWhenPlottedWithDefaultsThenAFigure) {
  const auto r = runCli("plot " + run("crosswind-hover") + " " + run("abrupt-stop") + " -o " +
                        figure("default.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(figure("default.png")));
}

TEST_F(PlotCliTest, GivenGroupsColumnsAndAWindowWhenPlottedThenThoseAreDrawn) {
  const auto r = plotKeepingTheScript(run("abrupt-stop") +
                                      " --panels swing,rotors,vx_ref --panels wind --from 14 --to "
                                      "17 -o " +
                                      figure("window.svg"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(figure("window.svg")));
  const std::string s = script();
  // THEN the panels asked for, in order: the groups expanded, the column, the second --panels
  EXPECT_EQ(ylabels(s), (std::vector<std::string>{"α [rad]", "β [rad]", "f1 [N]", "f2 [N]",
                                                  "f3 [N]", "f4 [N]", "v_x,ref [m/s]",
                                                  "wind x [m/s]", "wind y [m/s]", "wind z [m/s]"}));
  // ... over the window only: the axis, and the rows (the 100 Hz log from 14 s to 17 s)
  EXPECT_NE(s.find("set xrange [14:17]"), std::string::npos);
  const std::vector<double> t = times(s, 0);
  ASSERT_EQ(t.size(), 301u);
  EXPECT_DOUBLE_EQ(t.front(), 14.0);
  EXPECT_DOUBLE_EQ(t.back(), 17.0);
}

TEST_F(PlotCliTest, ThePapersSymbolsThetaAndUNamePitchAndThrust) {
  // `plot --help` gives the default panels as the paper names them: those names are accepted
  const auto r = plotKeepingTheScript(run("abrupt-stop") + " --panels theta,u --to 2 -o " +
                                      figure("paper.svg"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ylabels(script()), (std::vector<std::string>{"θ [rad]", "u [N]"}));
  EXPECT_NE(script().find("set xrange [0:2]"), std::string::npos);
  const auto help = runCli("plot --help");
  EXPECT_NE(help.output.find("theta and u are aliases of pitch and thrust"), std::string::npos)
      << help.output;
}

TEST_F(PlotCliTest, RunsOfOneScenarioAndControllerAreLabelledByTheirOverrides) {
  for (const char* d : {"1", "2"}) {
    const auto r = runCli(std::string("run hover --set duration_s=") + d + " --out " +
                          shellQuoted(dir_->path / (std::string("hover-") + d)));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto r =
      plotKeepingTheScript(shellQuoted(dir_->path / "hover-1") + " " +
                           shellQuoted(dir_->path / "hover-2") + " -o " + figure("overrides.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string s = script();
  EXPECT_NE(s.find("$run0 using 1:2 with lines lw 1.6 lc rgb '#1f77b4' title '(duration_s=1)'"),
            std::string::npos)
      << s.substr(s.find("plot $run0"), 400);
  EXPECT_NE(s.find("title '(duration_s=2)'"), std::string::npos);
  EXPECT_NE(s.find("set multiplot layout 5,1 columnsfirst title 'hover / "), std::string::npos)
      << "the part both labels share is the title";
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
