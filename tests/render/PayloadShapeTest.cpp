// The payload's drawn geometry without GL: the polyline through a chain's joints, a cable's
// sagging curve when slack (its length is the cable's, and it hangs below the chord), and which
// bodies touch the ground.

#include "render/PayloadShape.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"

namespace slungsim {
namespace {

/// The point of the chord top -> end at the same parameter as curve point k.
Eigen::Vector3d chordAt(const Eigen::Vector3d& top, const Eigen::Vector3d& end, int k, int n) {
  return top + (static_cast<double>(k) / n) * (end - top);
}

TEST(PayloadShapeTest, SlackCableCurveHasTheCablesLengthAndSagsBelowTheChord) {
  struct Case {
    Eigen::Vector3d top, end;
    double length_m;
  };
  const Case cases[] = {
      {{0, 0, 2}, {1, 0, 2}, 1.5},         // level chord
      {{0, 0, 2}, {0.3, 0.2, 1.1}, 1.5},   // steep
      {{1, -2, 5}, {2, -1, 5.5}, 3.0},     // the load above the attachment
      {{0, 0, 2}, {0.4, 0, 1.9}, 0.4125},  // barely slack
      {{0, 0, 2}, {0.05, 0, 1.95}, 2.0},   // very slack
  };
  for (const Case& c : cases) {
    const std::vector<Eigen::Vector3d> pts = slackCableCurve(c.top, c.end, c.length_m);
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(kSlackCableSegments) + 1);
    EXPECT_EQ(pts.front(), c.top);
    EXPECT_EQ(pts.back(), c.end);
    EXPECT_NEAR(polylineLength_m(pts), c.length_m, 1e-6 * c.length_m) << c.end.transpose();
    for (int k = 1; k < kSlackCableSegments; ++k) {
      const Eigen::Vector3d chord = chordAt(c.top, c.end, k, kSlackCableSegments);
      EXPECT_LT(pts[k].z(), chord.z() - 1e-4) << "point " << k << " not below the chord";
      // In the vertical plane through the two ends.
      const Eigen::Vector3d horizontal(c.end.x() - c.top.x(), c.end.y() - c.top.y(), 0.0);
      const Eigen::Vector3d plane_normal = horizontal.cross(Eigen::Vector3d::UnitZ()).normalized();
      EXPECT_NEAR((pts[k] - chord).dot(plane_normal), 0.0, 1e-9);
    }
    // The deepest point is the middle (a symmetric sag), deeper for a longer cable.
    const double mid_sag = chordAt(c.top, c.end, 6, 12).z() - pts[6].z();
    const std::vector<Eigen::Vector3d> longer = slackCableCurve(c.top, c.end, 1.2 * c.length_m);
    EXPECT_GT(chordAt(c.top, c.end, 6, 12).z() - longer[6].z(), mid_sag);
  }
}

TEST(PayloadShapeTest, SlackCableCurveOfOtherSegmentCountsAndAVerticalChord) {
  for (int n : {2, 3, 7, 12, 40}) {
    const auto pts = slackCableCurve({0, 0, 0}, {0.5, 0.5, -0.5}, 1.3, n);
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(n) + 1);
    EXPECT_NEAR(polylineLength_m(pts), 1.3, 1.3e-6) << n;
  }
  // A vertical chord sags sideways, still with the cable's length and its ends exact.
  const auto vertical = slackCableCurve({0, 0, 2}, {0, 0, 1}, 1.5);
  EXPECT_NEAR(polylineLength_m(vertical), 1.5, 1.5e-6);
  EXPECT_EQ(vertical.back(), Eigen::Vector3d(0, 0, 1));
  EXPECT_GT(std::abs(vertical[6].x()) + std::abs(vertical[6].y()), 0.1);
}

TEST(PayloadShapeTest, ATautOrStretchedCableIsStraight) {
  const auto taut = slackCableCurve({0, 0, 2}, {0, 0.6, 1.2}, 1.0);  // chord exactly 1 m
  ASSERT_EQ(taut.size(), 2u);
  const auto stretched = slackCableCurve({0, 0, 2}, {0, 0, 0.9}, 1.0);
  ASSERT_EQ(stretched.size(), 2u);
  EXPECT_EQ(stretched.back(), Eigen::Vector3d(0, 0, 0.9));
}

SceneInfo cableScene(double length_m) {
  SceneInfo scene = test::makeScene();
  scene.payload_kind = PayloadKind::Cable;
  scene.cable_length_m = length_m;
  return scene;
}

TEST(PayloadShapeTest, CableIsSlackOnlyWhenShorterThanItsLengthByMoreThanAMillimetre) {
  SimSample s = test::makeSample(0.0, {0, 0, 2}, 0.2, 1.5);
  EXPECT_FALSE(cableSlack(s, cableScene(1.5)));
  EXPECT_FALSE(cableSlack(s, cableScene(1.5009)));
  EXPECT_TRUE(cableSlack(s, cableScene(1.502)));
  EXPECT_FALSE(cableSlack(s, test::makeScene())) << "a rod is never slack";
  EXPECT_EQ(payloadPolyline(s, cableScene(1.5)).size(), 2u);
  const auto slack = payloadPolyline(s, cableScene(2.0));
  ASSERT_EQ(slack.size(), static_cast<std::size_t>(kSlackCableSegments) + 1);
  EXPECT_NEAR(polylineLength_m(slack), 2.0, 2e-6);
}

TEST(PayloadShapeTest, ChainPolylineRunsThroughEveryJointToTheLoad) {
  SimSample s = test::makeSample(0.0, {0, 0, 2}, 0.0);
  s.body.vehicles.front().p_attachment_W = {0, 0, 1.95};
  s.body.links.resize(3);
  s.body.links[0].p_end_W = {0.2, 0, 1.7};
  s.body.links[1].p_end_W = {0.1, 0.1, 1.4};
  s.body.links[2].p_end_W = {-0.1, 0, 1.2};
  s.body.p_mass_W = s.body.links[2].p_end_W;
  SceneInfo scene = test::makeScene();
  scene.payload_kind = PayloadKind::Chain;
  scene.payload_links = 3;
  const auto pts = payloadPolyline(s, scene);
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_EQ(pts[0], s.body.vehicles.front().p_attachment_W);
  EXPECT_EQ(pts[1], s.body.links[0].p_end_W);
  EXPECT_EQ(pts[2], s.body.links[1].p_end_W);
  EXPECT_EQ(pts[3], s.body.p_mass_W);
  // The rod is the straight hinge -> mass, whatever the links say.
  const auto rod = payloadPolyline(s, test::makeScene());
  ASSERT_EQ(rod.size(), 2u);
  EXPECT_EQ(rod[1], s.body.p_mass_W);
}

TEST(PayloadShapeTest, BodiesTouchTheGroundWithinTheirContactRadiusPlusAMillimetre) {
  SceneInfo scene = test::makeScene();
  scene.ground_height_m = 1.0;
  scene.vehicle_contact_radius_m = 0.05;
  scene.load_contact_radius_m = 0.02;
  SimSample s = test::makeSample(0.0, {0, 0, 1.0505}, 0.0);
  s.body.p_mass_W = {0.3, 0, 1.0205};
  EXPECT_FALSE(groundTouch(s, scene).vehicle) << "no ground: nothing touches";
  scene.ground_enabled = true;
  EXPECT_TRUE(groundTouch(s, scene).vehicle);
  EXPECT_TRUE(groundTouch(s, scene).load);
  s.body.vehicles.front().p_W.z() = 1.0515;
  s.body.p_mass_W.z() = 1.0215;
  EXPECT_FALSE(groundTouch(s, scene).vehicle);
  EXPECT_FALSE(groundTouch(s, scene).load);
  s.body.p_mass_W.z() = 0.9;  // sunk in: touching
  EXPECT_TRUE(groundTouch(s, scene).load);
  EXPECT_DOUBLE_EQ(scene.groundZ_m(), 1.0);
  scene.ground_enabled = false;
  EXPECT_DOUBLE_EQ(scene.groundZ_m(), 0.0);
}

}  // namespace
}  // namespace slungsim
