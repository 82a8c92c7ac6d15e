// Bad input on the slungsim command line: exit 2 with a positioned message, nothing written.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "CliTestSupport.hpp"

namespace slungsim {
namespace {

using testing::runCli;
using testing::TempDir;
using testing::world;

TEST(Cli, BadScenarioValueExitsTwoWithLocationAndWritesNothing) {
  TempDir dir("bad");
  const auto r = runCli("run " + world("hover") + " --set payload.mass_kg=-1 --out " +
                        (dir.path / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --set payload.mass_kg=-1: key 'payload.mass_kg': expected a "
                          "number in (0, 1e+06], got \"-1\""),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "out"));
}

TEST(Cli, UnknownKeyInAFileNamesFileLineAndKey) {
  TempDir dir("unknown");
  const auto file = dir.path / "w.yaml";
  std::ofstream(file) << "name: w\nvehicle:\n  mass_kg: 0.6\n  wings: 2\n";
  const auto r = runCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file.string() + ":4:3: key 'vehicle.wings': unknown key"),
            std::string::npos)
      << r.output;
}

TEST(Cli, MissingFileAndYamlSyntaxErrorExitTwo) {
  EXPECT_EQ(runCli("run /nonexistent.yaml").exit_code, 2);
  TempDir dir("syntax");
  const auto file = dir.path / "broken.yaml";
  std::ofstream(file) << "name: [unclosed\n";
  const auto r = runCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("YAML syntax error"), std::string::npos) << r.output;
}

TEST(Cli, ControlRateThatIsNotAWholeNumberOfTicksIsRejected) {
  const auto r = runCli("validate hover --set rates.control_hz=300");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("key 'rates.control_hz'"), std::string::npos) << r.output;
}

// Issue 12 (items 3, 4, 7, 8, 10): bad numbers are rejected by the loader, at the --set, before
// anything runs or is written; `validate` says the same as `run`.
TEST(Cli, BadNumbersExitTwoAtTheSetBeforeAnythingRuns) {
  TempDir dir("badnumbers");
  const std::vector<std::string> sets = {"sensors.latency_control_periods=2147483647",
                                         "sensors.latency_control_periods=1e12",
                                         "reference.cycles=2147483647",
                                         "seed=1e19",
                                         "seed=.inf",
                                         "vehicle.mass_kg=.inf",
                                         "payload.rod_length_m=.inf",
                                         "initial.yaw_rad=.inf",
                                         "gravity_m_s2=.inf",
                                         "duration_s=1e9",
                                         "duration_s=.inf",
                                         "rates.physics_hz=1e9",
                                         "controller.gains.max_tilt_rad=2",
                                         "wind.mean.from_azimuth_deg=1e308",
                                         "wind.mean.speed_m_s=1e308",
                                         "initial.alpha_rad=1.0",
                                         "initial.beta_rad=0.1",
                                         "initial.beta_rate_rad_s=0.5",
                                         "duration_s=",
                                         "duration_s=~"};
  // `run` with a sample (each run is a process start); `validate` with all of them.
  const std::vector<std::string> run_too = {"sensors.latency_control_periods=2147483647",
                                            "reference.cycles=2147483647", "vehicle.mass_kg=.inf",
                                            "initial.beta_rad=0.1", "duration_s="};
  for (const std::string& set : sets) {
    const bool run = std::find(run_too.begin(), run_too.end(), set) != run_too.end();
    for (const std::string command : {"validate", "run"}) {
      if (command == "run" && !run) continue;
      const auto out = dir.path / "out";
      const auto r = runCli(command + " abrupt-stop --set '" + set + "'" +
                            (command == "run" ? " --out " + out.string() : std::string()));
      EXPECT_EQ(r.exit_code, 2) << command << " " << set << ": " << r.output;
      EXPECT_NE(r.output.find("error: --set " + set + ": key '"), std::string::npos)
          << command << " " << set << ": " << r.output;
      EXPECT_FALSE(std::filesystem::exists(out)) << set;
    }
  }
}

TEST(Cli, HugeSetListIndexIsAPositionedUsageError) {
  const auto r = runCli("validate hover --set initial.position_m.99999999999999999999=1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set initial.position_m.99999999999999999999=1: key "
                          "'initial.position_m.99999999999999999999': list index "),
            std::string::npos)
      << r.output;
}

TEST(Cli, TextThatIsNotUtf8IsRejectedBeforeAnythingIsWritten) {
  TempDir dir("utf8");
  const auto out = dir.path / "out";
  auto r = runCli("run hover --set 'name=\xff' --set duration_s=0.1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set name=\\xff: not valid UTF-8 text"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto bad_path = dir.path / "w\xff.yaml";
  std::filesystem::copy_file(world("hover"), bad_path);
  r = runCli("run '" + bad_path.string() + "' --set duration_s=0.1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("w\\xff.yaml: the scenario path is not valid UTF-8"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, MisspeltWorldGetsASuggestionAndTheListOfWorlds) {
  const auto r = runCli("validate hovr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: hovr: no such file, and no shipped world of that name; did you "
                          "mean 'hover'? (shipped worlds: abrupt-stop-no-feedback, abrupt-stop, "),
            std::string::npos)
      << r.output;
}

TEST(Cli, SurprisingYamlIsRejectedWithAPosition) {
  TempDir dir("yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"just a scalar\n", ":1:1: expected a mapping of keys at the top level"},
      {"- a\n- b\n", ":1:1: expected a mapping of keys at the top level"},
      {"", ":1:1: expected a mapping of keys at the top level"},
      {"duration_s: 30\nduration_s: 5\n", ":2:1: key 'duration_s': duplicate key (first given at "},
      {"name: a\n---\nname: b\n", ":3:1: a second YAML document"},
      {"name: a\nduration_s: ~\n",
       ":2:1: key 'duration_s': expected a number in (0, 1e+07], got null"}};
  for (const auto& [text, message] : cases) {
    const auto file = dir.path / "w.yaml";
    std::ofstream(file) << text;
    const auto r = runCli("validate " + file.string());
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.output.find("error: " + file.string() + message), std::string::npos)
        << text << r.output;
  }
}

}  // namespace
}  // namespace slungsim
