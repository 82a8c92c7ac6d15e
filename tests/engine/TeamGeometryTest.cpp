// Contacts between a team's bodies (engine/TeamGeometry.hpp): the segment distance against
// closed forms and a brute-force search, and each kind of contact found and named.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/TeamGeometry.hpp"

namespace slungsim {
namespace {

using V = Eigen::Vector3d;

TEST(SegmentDistance, ClosedFormCases) {
  // crossing at right angles, h apart
  EXPECT_DOUBLE_EQ(segmentDistance_m(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0.3), V(0, 1, 0.3)), 0.3);
  // parallel, overlapping: their separation
  EXPECT_DOUBLE_EQ(segmentDistance_m(V(0, 0, 0), V(2, 0, 0), V(1, 0.5, 0), V(3, 0.5, 0)), 0.5);
  // collinear with a gap of 1
  EXPECT_DOUBLE_EQ(segmentDistance_m(V(0, 0, 0), V(1, 0, 0), V(2, 0, 0), V(3, 0, 0)), 1.0);
  // a point and a segment; two points
  EXPECT_DOUBLE_EQ(segmentDistance_m(V(0.5, 2, 0), V(0.5, 2, 0), V(0, 0, 0), V(1, 0, 0)), 2.0);
  EXPECT_DOUBLE_EQ(segmentDistance_m(V(0, 0, 0), V(0, 0, 0), V(3, 4, 0), V(3, 4, 0)), 5.0);
  // skew, the closest points beyond both ends: end to end, sqrt(1 + 1 + 1)
  EXPECT_DOUBLE_EQ(segmentDistance_m(V(0, 0, 0), V(-1, 0, 0), V(1, 1, 1), V(1, 2, 1)),
                   std::sqrt(3.0));
}

// The exact distance is at most a dense grid's minimum, and less by at most the grid's spacing
// times the segments' lengths.
TEST(SegmentDistance, NeverAboveABruteForceSearchAndCloseToIt) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const V p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
    const V q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
    constexpr int kGrid = 400;
    double grid = 1e9;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; j <= kGrid; ++j) {
        const double s = double(i) / kGrid, t = double(j) / kGrid;
        grid = std::min(grid, (p0 + s * (p1 - p0) - q0 - t * (q1 - q0)).norm());
      }
    }
    const double exact = segmentDistance_m(p0, p1, q0, q1);
    EXPECT_LE(exact, grid + 1e-12) << trial;
    EXPECT_GE(exact, grid - ((p1 - p0).norm() + (q1 - q0).norm()) / kGrid) << trial;
  }
}

TeamBodyParams twoOnAPointMass() {
  TeamBodyParams p;
  p.vehicles = {VehicleParams{}, VehicleParams{}};  // 0.05 m spheres
  p.payload.shape = PayloadShape::Sphere;
  for (std::size_t i = 0; i < 2; ++i) {
    TeamLine l;
    l.vehicle = i;
    l.line.length_m = 1.0;
    p.lines.push_back(l);
  }
  return p;
}

TEST(TeamClearance, APointMassOnTwoLinesIsNoContactAndReportsTheVehiclesGap) {
  const TeamBodyParams p = twoOnAPointMass();
  TeamModel team(p, 9.81, 1e-3);
  TeamInitialState s;
  s.line_dir_W = {V(0.6, 0, -0.8), V(-0.6, 0, -0.8)};  // vehicles 1.2 m apart
  team.setInitialState(s);
  const TeamClearance c = teamClearance(team.kinematics(), p, 0.005);
  EXPECT_FALSE(c.contact.has_value()) << c.contact->describe();
  EXPECT_NEAR(c.min_vehicle_gap_m, 1.2 - 0.1, 1e-12);
}

TEST(TeamClearance, VehiclesMovedTogetherTouchAndAreNamed) {
  const TeamBodyParams p = twoOnAPointMass();
  TeamModel team(p, 9.81, 1e-3);
  TeamInitialState s;
  const double half_angle = std::asin(0.045);  // centres 0.09 m apart: 0.01 m overlap
  s.line_dir_W = {V(std::sin(half_angle), 0, -std::cos(half_angle)),
                  V(-std::sin(half_angle), 0, -std::cos(half_angle))};
  team.setInitialState(s);
  const TeamClearance c = teamClearance(team.kinematics(), p, 0.005);
  ASSERT_TRUE(c.contact.has_value());
  EXPECT_EQ(c.contact->kind, TeamContactKind::VehicleVehicle);
  EXPECT_EQ(c.contact->describe(), "vehicles 0 and 1 touched");
  EXPECT_NEAR(c.min_vehicle_gap_m, -0.01, 1e-12);
}

TEST(TeamClearance, CrossedLinesTouchAndAVehicleOnAnotherLineIsNamed) {
  // a bar: lines from (+-0.5, 0, 0) crossed over to the other side, touching at mid-height
  TeamBodyParams p = twoOnAPointMass();
  p.lines[0].point_P_m = V(0.5, 0, 0);
  p.lines[1].point_P_m = V(-0.5, 0, 0);
  TeamModel team(p, 9.81, 1e-3);
  TeamInitialState s;
  s.line_dir_W = {V(0.6, 0, -0.8), V(-0.6, 0, -0.8)};  // vehicle 0 above x = -0.1, 1 above 0.1
  team.setInitialState(s);
  TeamClearance c = teamClearance(team.kinematics(), p, 0.005);
  ASSERT_TRUE(c.contact.has_value());
  EXPECT_EQ(c.contact->describe(), "lines 0 and 1 touched");
  // the same lines side by side in y, 0.2 m apart, do not touch, nor the vehicles
  p.lines[0].point_P_m = V(0.5, 0.1, 0);
  p.lines[1].point_P_m = V(-0.5, -0.1, 0);
  TeamModel apart(p, 9.81, 1e-3);
  apart.setInitialState(s);
  EXPECT_FALSE(teamClearance(apart.kinematics(), p, 0.005).contact.has_value());
  // vehicle 1 right on line 0's path: lines from (0,0,0) and (0.02,0,0), vehicle 1 low
  p.lines[0].point_P_m = V(0, 0, 0);
  p.lines[1].point_P_m = V(0.3, 0, 0);
  TeamModel hit(p, 9.81, 1e-3);
  TeamInitialState low;
  low.line_dir_W = {V(0, 0, -1), V(0.6, 0, -0.8)};
  low.line_distance_m = {1.0, 0.5};  // vehicle 1 at (0, 0, 0.4): on line 0
  hit.setInitialState(low);
  c = teamClearance(hit.kinematics(), p, 0.005);
  ASSERT_TRUE(c.contact.has_value());
  EXPECT_EQ(c.contact->describe(), "vehicle 1 touched line 0");
}

}  // namespace
}  // namespace slungsim
