// The typos on which yaml-cpp 0.7 alone allocates until the process dies (a ',' after a complete
// top-level node; issue 17, item 3), as a user meets them: a scenario file, a --set, an
// experiment file and an experiment's value. Each must exit 2 within 1 s with file:line:col.
// The CLI runs under hard limits (tests/support/BoundedRun.hpp: 512 MB of address space, 5 s of
// CPU), so a regression fails here instead of exhausting the shared machine.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "CliTestSupport.hpp"
#include "support/BoundedRun.hpp"

namespace slungsim {
namespace {

using testing::boundedCommand;
using testing::CliResult;
using testing::runShell;
using testing::TempDir;

// A rejection takes the CLI's start-up plus microseconds of parsing (tens of ms); 1 s is the
// issue's bound. The old code was killed by the limits after 5 s of CPU or died of bad_alloc.
constexpr double kRejectWithin_s = 1.0;

struct TimedResult {
  CliResult result;
  double elapsed_s;
};

TimedResult runBoundedCli(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  CliResult r = runShell(boundedCommand(std::string(SLUNGSIM_CLI_PATH) + " " + args) + " 2>&1");
  return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

std::string commaColumn(const std::string& line) {
  return std::to_string(line.rfind(',') + 1);
}

TEST(YamlTextCli, ATrailingCommaInAScenarioFileExitsTwoAtOnceWithItsPosition) {
  TempDir dir("yaml-comma");
  const std::vector<std::string> lines = {
      "&a,", "[a],", "\"a\",", "... ,", "--- &a,", "{\"name\": \"x\", \"duration_s\": 1},"};
  for (const std::string& line : lines) {
    const auto file = dir.path / "w.yaml";
    std::ofstream(file) << line << "\n";
    const TimedResult r = runBoundedCli("validate " + file.string());
    EXPECT_EQ(r.result.exit_code, 2) << line << ": " << r.result.output;
    EXPECT_LT(r.elapsed_s, kRejectWithin_s) << line;
    EXPECT_NE(
        r.result.output.find(file.string() + ":1:" + commaColumn(line) + ": YAML syntax error"),
        std::string::npos)
        << line << ": " << r.result.output;
  }
}

TEST(YamlTextCli, ATrailingCommaInASetValueExitsTwoAtOnceWithItsColumn) {
  for (const std::string set : {"initial.position_m=[3,0,0],", "name=\"x\","}) {
    const TimedResult r = runBoundedCli("validate hover --set '" + set + "'");
    EXPECT_EQ(r.result.exit_code, 2) << set << ": " << r.result.output;
    EXPECT_LT(r.elapsed_s, kRejectWithin_s) << set;
    const std::string value = set.substr(set.find('=') + 1);
    EXPECT_NE(r.result.output.find("--set " + set + ": key '" + set.substr(0, set.find('=')) +
                                   "': value is not valid YAML"),
              std::string::npos)
        << r.result.output;
    EXPECT_NE(r.result.output.find("(at 1:" + commaColumn(value) + " of the value)"),
              std::string::npos)
        << r.result.output;
  }
}

TEST(YamlTextCli, ATrailingCommaInAnExperimentExitsTwoAtOnceWithItsPosition) {
  TempDir dir("yaml-comma-experiment");
  const auto file = dir.path / "e.yaml";
  const std::string json = "{\"base\": \"hover\", \"seeds\": [1, 2]},";
  std::ofstream(file) << json << "\n";
  TimedResult r = runBoundedCli("sweep " + file.string() + " --dry-run");
  EXPECT_EQ(r.result.exit_code, 2) << r.result.output;
  EXPECT_LT(r.elapsed_s, kRejectWithin_s);
  EXPECT_NE(r.result.output.find(file.string() + ":1:" + commaColumn(json) + ": YAML syntax error"),
            std::string::npos)
      << r.result.output;

  // ... and a swept value with the typo, which becomes a --set of each run
  std::ofstream(file) << "base: hover\ngrid:\n  initial.position_m: ['[3,0,0],']\n";
  r = runBoundedCli("sweep " + file.string() + " --dry-run");
  EXPECT_EQ(r.result.exit_code, 2) << r.result.output;
  EXPECT_LT(r.elapsed_s, kRejectWithin_s);
  EXPECT_NE(r.result.output.find("key 'initial.position_m': value is not valid YAML"),
            std::string::npos)
      << r.result.output;
  EXPECT_NE(r.result.output.find("(at 1:8 of the value)"), std::string::npos) << r.result.output;
}

}  // namespace
}  // namespace slungsim
