// The ground on the command line: a hard touchdown is its own status and exit code (6).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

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

/// The number after `prefix` in `text` (NaN when `prefix` is absent).
double numberAfter(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find(prefix);
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + prefix.size()));
}

constexpr double kG = 9.81;
constexpr double kDt = 1e-3;  // the worlds' physics step
// The reported impact speed is the closing speed before the step that first sees the contact:
// within one step of free fall (g dt) of the speed at the contact instant, plus the ground's
// 0.1 mm contact margin (g 1e-4 / v < 1e-3 m/s here).
constexpr double kSpeedTolerance = kG * kDt + 1e-3;

const std::string kFallingCable =
    "run slack-cable-liftoff --set controller.name=constant "
    "--set controller.gains.hover_thrust_fraction=0 --set initial.position_m=[0,0,3] "
    "--set initial.load_distance_m=1.5 --set duration_s=3";

TEST(GroundCli, ALoadHittingTheGroundHardExitsSixNamingTheLoadItsSpeedAndLimit) {
  // GIVEN the hover world 3 m up, the ground on, thrust 20 % of hover: the load (its 1 cm sphere
  //       2.79 m up) lands first, faster than 2 m/s and slower than free fall, sqrt(2 g h) = 7.4
  TempDir dir("load-crash");
  const auto r = runCli(
      "run hover --set controller.name=constant --set controller.gains.hover_thrust_fraction=0.2 "
      "--set initial.position_m=[0,0,3] --set ground.enabled=true --out " +
      dir.path.string());
  EXPECT_EQ(r.exit_code, 6) << r.output;
  const double speed = numberAfter(r.output, "the load touched the ground at ");
  EXPECT_GT(speed, 2.0) << r.output;
  EXPECT_LT(speed, std::sqrt(2 * kG * (3 - 0.2 * std::cos(0.1) - 0.01)));
  EXPECT_NE(r.output.find("m/s (limits.max_load_touchdown_speed_m_s = 2 m/s)"), std::string::npos)
      << r.output;
  // and the summary says the same
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["status"], "crashed");
  EXPECT_NEAR(summary["ground"]["load_touchdown_speed_m_s"].get<double>(), speed, 1e-4 * speed);
  EXPECT_EQ(summary["ground"]["load_touchdown_speed_limit_m_s"], 2.0);
}

TEST(GroundCli, ALoadFallingOnATautCableCrashesWhenItLandsFirst) {
  // GIVEN rotors off, the vehicle 3 m up, the load 1.5 m below it: it lands first, its sphere
  //       (5 cm) after 1.45 m of free fall, at sqrt(2 g 1.45) = 5.33 m/s > 2 m/s
  const auto r = runCli(kFallingCable);
  EXPECT_EQ(r.exit_code, 6) << r.output;
  EXPECT_NEAR(numberAfter(r.output, "the load touched the ground at "), std::sqrt(2 * kG * 1.45),
              kSpeedTolerance)
      << r.output;
}

TEST(GroundCli, AVehicleFallingOntoItsLoadCrashesNamingBothAndTheSmallerLimit) {
  // GIVEN the same fall with the load's limit raised to 6 m/s: the load lands and rests, the
  //       vehicle falls on until the spheres (5 cm each) meet, its centre 0.15 m up: after
  //       2.85 m of free fall, sqrt(2 g 2.85) = 7.48 m/s, above the vehicle's 2 m/s
  TempDir dir("vehicle-load");
  const auto r = runCli(kFallingCable + " --set limits.max_load_touchdown_speed_m_s=6 --out " +
                        dir.path.string());
  EXPECT_EQ(r.exit_code, 6) << r.output;
  EXPECT_NEAR(numberAfter(r.output, "the vehicle and the load touched at "),
              std::sqrt(2 * kG * 2.85), kSpeedTolerance)
      << r.output;
  EXPECT_NE(r.output.find("m/s (limits.max_touchdown_speed_m_s = 2 m/s)"), std::string::npos)
      << r.output;
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["ground"]["load_touchdowns"], 1);
  EXPECT_NEAR(summary["ground"]["load_touchdown_speed_m_s"].get<double>(), std::sqrt(2 * kG * 1.45),
              kSpeedTolerance);
  EXPECT_EQ(summary["ground"]["touchdowns"], 0);  // the vehicle never reached the ground
}

TEST(GroundCli, TheLiftOffLoadRestsAndIsLiftedWithoutLanding) {
  // GIVEN the shipped lift-off: the load resting on the ground under a slack cable
  TempDir dir("liftoff");
  const auto r = runCli("run slack-cable-liftoff --out " + dir.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // THEN its one contact onset is the rest it starts in (at no speed), none after the lift
  const auto summary = nlohmann::json::parse(readFile(dir.path / "summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["ground"]["load_touchdowns"], 1);
  EXPECT_EQ(summary["ground"]["load_touchdown_speed_m_s"], 0.0);
  EXPECT_EQ(summary["ground"]["touchdowns"], 0);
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
