// `render --from` reads telemetry through the one checked reader (engine/TelemetryReader.hpp),
// as `plot` does: every corrupted file of issue 17 item 6 (NaN in a position, a rotor force, the
// wind or the swing, Inf in the mass, rows ending early, time going backwards, bad cells and
// headers) is an exit-2 error naming file:line:col and the column, with nothing written; a FIFO
// is refused at once; a diverged run renders its rows before the NaN.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "cli/CliTestSupport.hpp"
#include "cli/CorruptTelemetry.hpp"

namespace {

namespace fs = std::filesystem;
using slungsim::testing::CliResult;
using slungsim::testing::runCli;
using slungsim::testing::runShell;
using slungsim::testing::shellQuoted;
using slungsim::testing::TempDir;

const std::string kSmall = " --width 160 --height 90 ";

int countPngs(const fs::path& dir) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

class ReplayTelemetryCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("replay-telemetry");
    const CliResult r = runCli("run hover --set duration_s=0.3 --out " + shellQuoted(good()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path good() { return dir_->path / "good"; }
  static TempDir* dir_;
};
TempDir* ReplayTelemetryCliTest::dir_ = nullptr;

TEST_F(ReplayTelemetryCliTest, EveryCorruptedFileIsAPositionedErrorAndNothingIsWritten) {
  const fs::path run = dir_->path / "bad", out = dir_->path / "out";
  const std::string csv = slungsim::testing::readFile(good() / "telemetry.csv");
  for (const auto& c :
       slungsim::testing::corruptions(slungsim::testing::simulatedTimeText(good()))) {
    slungsim::testing::copyRun(good(), run);
    const std::vector<std::string> words = c.apply(run, csv);
    const CliResult r = runCli("render --from " + shellQuoted(run) + " --out " + shellQuoted(out) +
                               kSmall + "--frames");
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    for (const std::string& w : words) {
      EXPECT_NE(r.output.find(w), std::string::npos) << c.name << ": '" << w << "' in " << r.output;
    }
    EXPECT_LT(r.output.size(), 2000u) << c.name << ": what it quotes of the file is cut";
    EXPECT_FALSE(fs::exists(out)) << c.name;
    EXPECT_FALSE(fs::exists(run / "flight.mp4")) << c.name;
  }
}

TEST_F(ReplayTelemetryCliTest, AFifoIsRefusedAtOnce) {
  const fs::path run = dir_->path / "fifo", out = dir_->path / "fifo-out";
  slungsim::testing::copyRun(good(), run);
  fs::remove(run / "telemetry.csv");
  ASSERT_EQ(::mkfifo((run / "telemetry.csv").c_str(), 0600), 0);
  // Bounded by `timeout` only so that a reader waiting on the FIFO fails here instead of hanging
  // the suite: the refusal itself takes no time.
  const CliResult r =
      runShell("timeout -k 5 60 " + std::string(SLUNGSIM_CLI_PATH) + " render --from " +
               shellQuoted(run) + " --out " + shellQuoted(out) + kSmall + " 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("telemetry.csv: not a regular file (a FIFO)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReplayTelemetryCliTest, ADivergedRunRendersItsRowsBeforeTheNaN) {
  // GIVEN the 31 rows (100 Hz) of a run that diverged, the last 3 holding NaN
  const fs::path run = dir_->path / "diverged", out = dir_->path / "diverged-out";
  slungsim::testing::copyRun(good(), run);
  slungsim::testing::makeDiverged(run, 3);
  // WHEN it is rendered at the log rate THEN one frame per finite row: 28
  const CliResult r = runCli("render --from " + shellQuoted(run) + " --out " + shellQuoted(out) +
                             kSmall + "--fps 100 --frames --no-video");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the run diverged: its last 3 telemetry rows (from t = 0.28 s) hold "
                          "NaN/Inf; rendering the 28 rows before them"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(countPngs(out / "frames"), 28);
}

}  // namespace
