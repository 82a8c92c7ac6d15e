// reference.kind: waypoints in the scenario loader: the list, the held yaw, the round trip through
// scenario.yaml, and positioned errors for bad waypoints.

#include <gtest/gtest.h>

#include <string>

#include "support/LoaderErrors.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioSchema.hpp"

namespace slungsim {
namespace {

using testing::errorOf;

const std::string kThreeWaypoints =
    "reference:\n"
    "  kind: waypoints\n"
    "  yaw_rad: 0.2\n"
    "  waypoints:\n"
    "    - {t_s: 1, position_m: [0, 0, 5]}\n"
    "    - {t_s: 4, position_m: [2, 0, 5.5], yaw_rad: 1}\n"
    "    - {t_s: 9, position_m: [3, 1, 5]}\n";

TEST(WaypointsSection, ReadsTheWaypointsAndHoldsAnOmittedYaw) {
  // GIVEN three waypoints, the first and the last without a yaw, reference.yaw_rad 0.2
  const Scenario sc = ScenarioLoader::loadString(kThreeWaypoints, "test.yaml");
  ASSERT_EQ(sc.reference.kind, ReferenceSpec::Kind::Waypoints);
  ASSERT_EQ(sc.reference.waypoints.size(), 3u);
  // THEN the first takes reference.yaw_rad, the last the one before it
  EXPECT_EQ(sc.reference.waypoints[0].yaw_rad, 0.2);
  EXPECT_EQ(sc.reference.waypoints[1].yaw_rad, 1.0);
  EXPECT_EQ(sc.reference.waypoints[2].yaw_rad, 1.0);
  EXPECT_EQ(sc.reference.waypoints[1].position_W_m, Eigen::Vector3d(2, 0, 5.5));
  // ... and the reference the run flies passes through them at their times
  const auto ref = makeReference(sc.reference);
  EXPECT_EQ(ref->at(4.0).p_W, Eigen::Vector3d(2, 0, 5.5));
  EXPECT_EQ(ref->at(9.0).p_W, Eigen::Vector3d(3, 1, 5));
  EXPECT_EQ(ref->at(0.0).p_W, Eigen::Vector3d(0, 0, 5));  // before the first: held
  EXPECT_EQ(ref->at(20.0).yaw_rad, 1.0);
}

TEST(WaypointsSection, ScenarioYamlLoadsBackToTheSameWaypoints) {
  const Scenario sc = ScenarioLoader::loadString(kThreeWaypoints, "test.yaml");
  const Scenario again = ScenarioLoader::loadString(resolvedScenarioYaml(sc), "scenario.yaml");
  ASSERT_EQ(again.reference.waypoints.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(again.reference.waypoints[i].t_s, sc.reference.waypoints[i].t_s);
    EXPECT_EQ(again.reference.waypoints[i].position_W_m, sc.reference.waypoints[i].position_W_m);
    EXPECT_EQ(again.reference.waypoints[i].yaw_rad, sc.reference.waypoints[i].yaw_rad);
  }
  // ... while a scenario without waypoints writes no `waypoints` key (its scenario.yaml unchanged)
  const Scenario hover = ScenarioLoader::loadString("name: h\n", "test.yaml");
  EXPECT_EQ(resolvedScenarioYaml(hover).find("waypoints"), std::string::npos);
}

TEST(WaypointsSection, AnotherKindIgnoresTheListButStillChecksIt) {
  // GIVEN the waypoints file switched to a setpoint with --set: it loads, the setpoint is flown
  const Scenario sc =
      ScenarioLoader::loadString(kThreeWaypoints, "test.yaml", {"reference.kind=setpoint"});
  EXPECT_EQ(makeReference(sc.reference)->at(4.0).p_W, sc.reference.position_W_m);
  // ... and the list is read whatever the kind, so an error in it is still an error
  EXPECT_EQ(errorOf(kThreeWaypoints, {"reference.kind=setpoint", "reference.waypoints.2.t_s=4"}),
            "--set reference.waypoints.2.t_s=4: key 'reference.waypoints.2.t_s': expected a time "
            "after the previous waypoint's (4 s), got 4 s");
}

TEST(WaypointsSection, BadWaypointsAreErrorsAtTheirKey) {
  const std::string head = "reference:\n  kind: waypoints\n  waypoints:\n";
  // times strictly increase (equal is an error, as is going back)
  EXPECT_EQ(errorOf(head + "    - {t_s: 1, position_m: [0, 0, 5]}\n"
                           "    - {t_s: 1, position_m: [2, 0, 5]}\n"),
            "test.yaml:5:13: key 'reference.waypoints.1.t_s': expected a time after the previous "
            "waypoint's (1 s), got 1 s");
  EXPECT_EQ(errorOf(head + "    - {t_s: 2, position_m: [0, 0, 5]}\n"
                           "    - {t_s: 1.9999999, position_m: [2, 0, 5]}\n"),
            "test.yaml:5:13: key 'reference.waypoints.1.t_s': expected a time after the previous "
            "waypoint's (2 s), got 1.9999999 s");
  // the first time >= 0; positions finite
  EXPECT_EQ(errorOf(head + "    - {t_s: -1, position_m: [0, 0, 5]}\n"),
            "test.yaml:4:13: key 'reference.waypoints.0.t_s': expected a number in [0, 1e+07], "
            "got \"-1\"");
  EXPECT_EQ(errorOf(head + "    - {t_s: 1, position_m: [0, .nan, 5]}\n"),
            "test.yaml:4:28: key 'reference.waypoints.0.position_m': expected a list of 3 numbers "
            "[x, y, z], each a number in [-1e+06, 1e+06], got [\"0\", \".nan\", \"5\"]");
  // t_s and position_m are required; a misspelt key gets its "did you mean" first
  EXPECT_EQ(errorOf(head + "    - {position_m: [0, 0, 5]}\n"),
            "test.yaml:4:7: key 'reference.waypoints.0': expected key 't_s' in every waypoint");
  EXPECT_EQ(errorOf(head + "    - {t_s: 1, position: [0, 0, 5]}\n"),
            "test.yaml:4:16: key 'reference.waypoints.0.position': unknown key (see "
            "worlds/README.md for the schema); did you mean 'position_m'?");
  EXPECT_EQ(errorOf(head + "    - {t_s: 1, position_m: [0, 0, 5], yaw: 1}\n"),
            "test.yaml:4:39: key 'reference.waypoints.0.yaw': unknown key (see worlds/README.md "
            "for the schema); did you mean 'yaw_rad'?");
  // at least one waypoint for the kind; a list of mappings
  EXPECT_EQ(errorOf(head + "    []\n"),
            "test.yaml:4:5: key 'reference.waypoints': expected at least one waypoint, got an "
            "empty list");
  EXPECT_EQ(errorOf("reference:\n  kind: waypoints\n"),
            "test.yaml:2:9: key 'reference.kind': kind waypoints needs the list 'waypoints' of "
            "one or more waypoints ([{t_s: ..., position_m: [x, y, z]}, ...])");
  EXPECT_EQ(errorOf("name: t\n", {"reference.kind=waypoints"}),
            "--set reference.kind=waypoints: key 'reference.kind': kind waypoints needs the list "
            "'waypoints' of one or more waypoints ([{t_s: ..., position_m: [x, y, z]}, ...])");
  EXPECT_EQ(errorOf(head + "    {t_s: 1}\n"),
            "test.yaml:4:5: key 'reference.waypoints': expected a list of mappings, got a mapping");
}

}  // namespace
}  // namespace slungsim
