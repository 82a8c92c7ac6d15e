// `slungsim plot` reads telemetry through the one checked reader (engine/TelemetryReader.hpp):
// every corrupted file of issue 17 item 6 is an exit-2 error naming file:line:col and the column
// and no figure is written; a FIFO is refused at once; a huge header is not echoed; a diverged
// run's NaN tail is left out of the figure.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "cli/CliTestSupport.hpp"
#include "cli/CorruptTelemetry.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;
using testing::runCli;
using testing::runShell;
using testing::shellQuoted;
using testing::TempDir;

class PlotTelemetryCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("plot-telemetry");
    const auto r = runCli("run hover --set duration_s=0.3 --out " + shellQuoted(good()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path good() { return dir_->path / "good"; }
  static TempDir* dir_;
};
TempDir* PlotTelemetryCliTest::dir_ = nullptr;

TEST_F(PlotTelemetryCliTest, EveryCorruptedFileIsAPositionedErrorAndNoFigure) {
  const fs::path run = dir_->path / "bad", figure = dir_->path / "bad.png";
  const std::string csv = testing::readFile(good() / "telemetry.csv");
  for (const testing::Corruption& c : testing::corruptions(testing::simulatedTimeText(good()))) {
    testing::copyRun(good(), run);
    const std::vector<std::string> words = c.apply(run, csv);
    const auto r = runCli("plot " + shellQuoted(run) + " -o " + shellQuoted(figure));
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    for (const std::string& w : words) {
      EXPECT_NE(r.output.find(w), std::string::npos) << c.name << ": '" << w << "' in " << r.output;
    }
    EXPECT_LT(r.output.size(), 2000u) << c.name << ": what it quotes of the file is cut";
    EXPECT_FALSE(fs::exists(figure)) << c.name;
  }
}

TEST_F(PlotTelemetryCliTest, AFifoIsRefusedAtOnce) {
  const fs::path run = dir_->path / "fifo", figure = dir_->path / "fifo.png";
  testing::copyRun(good(), run);
  fs::remove(run / "telemetry.csv");
  ASSERT_EQ(::mkfifo((run / "telemetry.csv").c_str(), 0600), 0);
  // Bounded by `timeout` only so that a reader waiting on the FIFO fails here instead of hanging
  // the suite: the refusal itself takes no time.
  const auto r = runShell("timeout -k 5 60 " + std::string(SLUNGSIM_CLI_PATH) + " plot " +
                          shellQuoted(run) + " -o " + shellQuoted(figure) + " 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("telemetry.csv: not a regular file (a FIFO)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(figure));
}

TEST_F(PlotTelemetryCliTest, ADivergedRunIsPlottedUpToItsLastFiniteRow) {
  const fs::path run = dir_->path / "diverged", figure = dir_->path / "diverged.svg";
  testing::copyRun(good(), run);
  testing::makeDiverged(run, 3);
  const auto r = runCli("plot " + shellQuoted(run) + " -o " + shellQuoted(figure));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the run diverged: its last 3 rows (from t = 0.28 s) hold NaN/Inf; "
                          "plotted up to the last finite row"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(figure));
  // The same NaN under a run that says it completed is an error.
  testing::copyRun(good(), run);
  std::string csv = testing::readFile(run / "telemetry.csv");
  testing::setCell(csv, 30, "x", "nan");
  testing::writeText(run / "telemetry.csv", csv);
  const auto bad = runCli("plot " + shellQuoted(run) + " -o " + shellQuoted(figure));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("telemetry.csv:30:"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace slungsim
