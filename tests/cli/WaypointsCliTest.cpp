// reference.kind: waypoints on the command line: today's single-vehicle hover flies three
// waypoints and ends at the last; a bad waypoint exits 2 naming its place, with no run folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "CliTestSupport.hpp"

namespace slungsim {
namespace {

using testing::readFile;
using testing::runCli;
using testing::TempDir;

// The hover world's vehicle, payload and law (sliding mode, defaults), starting at rest at the
// first waypoint: 2.06 m of climb and forward flight in 4 s, then 1.50 m in 5 s, then a 6 s hold.
const char* kWaypointsWorld =
    "name: waypoints-hover\n"
    "description: \"the hover vehicle flies three waypoints\"\n"
    "duration_s: 16\n"
    "rates: {physics_hz: 1000, control_hz: 250, log_hz: 100}\n"
    "initial:\n"
    "  position_m: [0, 0, 5]\n"
    "reference:\n"
    "  kind: waypoints\n"
    "  waypoints:\n"
    "    - {t_s: 1, position_m: [0, 0, 5]}\n"
    "    - {t_s: 5, position_m: [2, 0, 5.5]}\n"
    "    - {t_s: 10, position_m: [3, 1, 5]}\n";

std::filesystem::path writeWorld(const TempDir& dir, const std::string& text) {
  const std::filesystem::path path = dir.path / "waypoints.yaml";
  std::ofstream(path) << text;
  return path;
}

/// The telemetry row at time `t` (its first field), split at commas; empty if there is none.
std::vector<std::string> rowAt(const std::string& csv, const std::string& t) {
  std::istringstream lines(csv);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(t + ",", 0) != 0) continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    return fields;
  }
  return {};
}

std::size_t column(const std::string& csv, const std::string& name) {
  const std::vector<std::string> header = rowAt(csv, "t");
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

TEST(WaypointsCli, TheHoverVehicleFliesThreeWaypointsAndEndsAtTheLast) {
  TempDir dir("waypoints");
  const auto r = runCli("run " + writeWorld(dir, kWaypointsWorld).string() + " --out " +
                        (dir.path / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = readFile(dir.path / "run" / "telemetry.csv");
  // THEN the logged reference is each waypoint at its time, exactly (shortest round-trip text)
  const std::vector<std::pair<std::string, std::vector<std::string>>> waypoints = {
      {"1", {"0", "0", "5"}}, {"5", {"2", "0", "5.5"}}, {"10", {"3", "1", "5"}}};
  for (const auto& [t, p] : waypoints) {
    const std::vector<std::string> row = rowAt(csv, t);
    ASSERT_FALSE(row.empty()) << "no row at t = " << t;
    EXPECT_EQ(row.at(column(csv, "x_ref")), p[0]) << "t = " << t;
    EXPECT_EQ(row.at(column(csv, "y_ref")), p[1]) << "t = " << t;
    EXPECT_EQ(row.at(column(csv, "z_ref")), p[2]) << "t = " << t;
  }
  // ... it passes the middle one moving (flown through, not stopped at): v_ref there is the
  //     spline's interior velocity, 0.71 m/s along x
  EXPECT_GT(std::stod(rowAt(csv, "5").at(column(csv, "vx_ref"))), 0.5);
  // ... and the vehicle follows it: within 0.2 m all along (measured 0.084 m) and within 2 cm of
  //     the last waypoint at the end, 6 s after it (measured 1.8 mm). Not closed forms: the
  //     law's tracking error, bounded well above the measurement but far below the 3.2 m flown
  const auto summary = nlohmann::json::parse(readFile(dir.path / "run" / "summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["reference"], "waypoints");
  EXPECT_LT(summary["metrics"]["tracking_error_max_m"].get<double>(), 0.2);
  const auto& final_p = summary["metrics"]["final_position_m"];
  const double dx = final_p[0].get<double>() - 3, dy = final_p[1].get<double>() - 1,
               dz = final_p[2].get<double>() - 5;
  EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.02) << final_p.dump();
  EXPECT_TRUE(summary["metrics"]["abrupt_stops"].empty());
}

TEST(WaypointsCli, ATimeGoingBackExitsTwoNamingTheWaypointAndWritesNothing) {
  TempDir dir("waypoints-bad");
  std::string bad = kWaypointsWorld;
  bad.replace(bad.find("t_s: 10"), 7, "t_s: 4 ");
  const auto r =
      runCli("run " + writeWorld(dir, bad).string() + " --out " + (dir.path / "run").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("waypoints.yaml:12:13: key 'reference.waypoints.2.t_s': expected a time "
                          "after the previous waypoint's (5 s), got 4 s"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "run"));
}

}  // namespace
}  // namespace slungsim
