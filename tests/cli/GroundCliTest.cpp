// The ground on the command line: a hard touchdown is its own status and exit code (6).

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "CliTestSupport.hpp"

namespace slungsim {
namespace {

using testing::readFile;
using testing::runCli;
using testing::TempDir;

TEST(GroundCli, AHardTouchdownExitsSixWithTheSpeedAndKeepsTelemetry) {
  // GIVEN the rotors off, 0.5 m of free fall onto a ground at 1 m: sqrt(2 g h) = 3.13 m/s > 2
  TempDir dir("crash");
  const auto r = runCli(
      "run free-swing --set controller.gains.hover_thrust_fraction=0 "
      "--set initial.position_m=[0,0,1.55] --set initial.pitch_rad=0 --set initial.alpha_rad=1.5 "
      "--set payload.alpha_limit.enabled=false --set ground.enabled=true --set ground.height_m=1 "
      "--out " +
      dir.path.string());
  // THEN exit 6, the speed in the message and in the summary, telemetry up to the touchdown
  EXPECT_EQ(r.exit_code, 6) << r.output;
  EXPECT_NE(r.output.find("touched down at 3.1"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["status"], "crashed");
  EXPECT_NEAR(summary["ground"]["touchdown_speed_m_s"].get<double>(), 3.13, 0.01);
  EXPECT_EQ(summary["ground"]["touchdowns"], 1);
  const std::string csv = readFile(dir.path / "telemetry.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 300);  // 1 kHz log, 0.32 s of fall
}

TEST(GroundCli, WithoutAGroundTheSummaryHasNoGroundObject) {
  TempDir dir("noground");
  const auto r = runCli("run hover --set duration_s=0.1 --out " + dir.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_FALSE(summary.contains("ground"));
}

}  // namespace
}  // namespace slungsim
