#include "engine/QuadraticDrag.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/ConstantWind.hpp"

namespace slungsim {
namespace {

constexpr double kRho = 1.2;

std::shared_ptr<const WindField> wind(const Eigen::Vector3d& v) {
  return std::make_shared<ConstantWind>(v);
}

DragParams vehicleOnly(const Eigen::Vector3d& cd_area) {
  DragParams p;
  p.air_density_kg_m3 = kRho;
  p.vehicle_cd_area_B_m2 = cd_area;
  return p;
}

/// Rod from hinge at (0, 0, 5) at angle alpha toward +x, rigid, hinge at rest, rod rate w.
BodyKinematics hangingRod(double alpha_rad, double length_m, double rate_rad_s = 0.0) {
  BodyKinematics b;
  b.vehicles.front().p_W = b.vehicles.front().p_attachment_W = Eigen::Vector3d(0.0, 0.0, 5.0);
  b.links[0].dir_W = Eigen::Vector3d(std::sin(alpha_rad), 0.0, -std::cos(alpha_rad));
  b.links[0].length_m = length_m;
  b.links[0].p_mid_W = b.vehicles.front().p_attachment_W + 0.5 * length_m * b.links[0].dir_W;
  b.p_mass_W = b.vehicles.front().p_attachment_W + length_m * b.links[0].dir_W;
  const Eigen::Vector3d tangent(std::cos(alpha_rad), 0.0, std::sin(alpha_rad));  // d(dir)/d(alpha)
  b.links[0].v_mid_W = rate_rad_s * 0.5 * length_m * tangent;
  b.v_mass_W = rate_rad_s * length_m * tangent;
  LinkKinematics& rod = b.links[0];
  rod.p_top_W = b.vehicles.front().p_attachment_W;
  rod.p_end_W = b.p_mass_W;
  rod.v_end_W = b.v_mass_W;
  return b;
}

Eigen::Vector3d momentAbout(const ForceAccumulator& acc, const Eigen::Vector3d& point,
                            BodyId body) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& f : acc.forces) {
    if (f.body == body) m += (f.point_W - point).cross(f.force_W);
  }
  return m;
}

TEST(QuadraticDragTest, GivenStillVehicleInWind_ThenPushedDownwindByHalfRhoCdAV2) {
  // GIVEN an isotropic body (CdA = 0.02 m^2) at rest, wind 5 m/s toward +x
  QuadraticDrag drag(vehicleOnly(Eigen::Vector3d::Constant(0.02)), wind({5.0, 0.0, 0.0}));
  BodyKinematics body;
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  // THEN F = +1/2 rho CdA |v|^2 along +x = 0.3 N, at the CoM on the vehicle
  ASSERT_EQ(acc.forces.size(), 1u);
  EXPECT_EQ(acc.forces[0].body, vehicleBody(0));
  EXPECT_EQ(acc.forces[0].point_W, body.vehicles.front().p_W);
  EXPECT_TRUE(acc.forces[0].force_W.isApprox(Eigen::Vector3d(0.3, 0.0, 0.0), 1e-12));
  EXPECT_TRUE(acc.aero.vehicles.front().drag_W.isApprox(Eigen::Vector3d(0.3, 0.0, 0.0), 1e-12));
}

TEST(QuadraticDragTest, GivenVehicleMovingWithTheWind_ThenNoDrag) {
  QuadraticDrag drag(vehicleOnly(Eigen::Vector3d(0.01, 0.02, 0.04)), wind({3.0, -1.0, 0.5}));
  BodyKinematics body;
  body.vehicles.front().v_W = Eigen::Vector3d(3.0, -1.0, 0.5);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  EXPECT_EQ(acc.aero.vehicles.front().drag_W, Eigen::Vector3d::Zero());
}

TEST(QuadraticDragTest, GivenVehicleMovingInStillAir_ThenDragOpposesVelocity) {
  QuadraticDrag drag(vehicleOnly(Eigen::Vector3d::Constant(0.02)), nullptr);  // null = still air
  BodyKinematics body;
  body.vehicles.front().v_W = Eigen::Vector3d(3.0, -4.0, 0.0);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  EXPECT_TRUE(acc.aero.vehicles.front().drag_W.isApprox(
      -0.5 * kRho * 0.02 * 5.0 * body.vehicles.front().v_W, 1e-12));
}

TEST(QuadraticDragTest, GivenYawedAnisotropicBody_ThenUsesCdAOfTheBodyAxisFacingTheFlow) {
  // GIVEN yaw 90° (body x = world y) and CdA_B = (0.01, 0.03, 0.05); flow along world x = body -y
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d f =
      QuadraticDrag::vehicleDrag_W_N(kRho, {0.01, 0.03, 0.05}, R, {2.0, 0.0, 0.0});
  // THEN F = -1/2 rho CdA_y |v| v
  EXPECT_TRUE(f.isApprox(Eigen::Vector3d(-0.5 * kRho * 0.03 * 4.0, 0.0, 0.0), 1e-12))
      << f.transpose();
}

TEST(QuadraticDragTest, GivenStillMassInWind_ThenSphereDragDownwindAtTheMass) {
  DragParams p;
  p.air_density_kg_m3 = kRho;
  p.mass_diameter_m = 0.05;  // C_d 0.47 default
  QuadraticDrag drag(p, wind({0.0, 3.0, 0.0}));
  const BodyKinematics body = hangingRod(0.0, 0.2);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  const double area = std::numbers::pi / 4.0 * 0.05 * 0.05;
  ASSERT_EQ(acc.forces.size(), 1u);
  EXPECT_EQ(acc.forces[0].body, linkBody(0));
  EXPECT_EQ(acc.forces[0].point_W, body.p_mass_W);
  EXPECT_TRUE(acc.aero.drag_mass_W.isApprox(
      Eigen::Vector3d(0.0, 0.5 * kRho * 0.47 * area * 9.0, 0.0), 1e-12));
}

TEST(QuadraticDragTest, GivenTiltedRodInWind_ThenMassDragMomentAboutHingeIsRCrossF) {
  // GIVEN the mass at alpha = 0.3 rad, l = 0.2 m, wind 6 m/s toward +x
  DragParams p;
  p.air_density_kg_m3 = kRho;
  p.mass_diameter_m = 0.05;
  QuadraticDrag drag(p, wind({6.0, 0.0, 0.0}));
  const double alpha = 0.3, l = 0.2;
  const BodyKinematics body = hangingRod(alpha, l);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  const double f = 0.5 * kRho * 0.47 * std::numbers::pi / 4.0 * 0.05 * 0.05 * 36.0;
  // THEN M_hinge = r x F = (0, -l cos(alpha) F, 0): a negative y-moment, which swings the mass
  // toward +x (downwind, increasing alpha)
  const Eigen::Vector3d m = momentAbout(acc, body.vehicles.front().p_attachment_W, linkBody(0));
  EXPECT_NEAR(m.y(), -l * std::cos(alpha) * f, 1e-12);
  EXPECT_NEAR(m.x(), 0.0, 1e-15);
  EXPECT_NEAR(m.z(), 0.0, 1e-15);
}

TEST(QuadraticDragTest, GivenObliqueFlowOnRod_ThenRodDragIsNormalOnlyAndMatchesCylinderFormula) {
  DragParams p;
  p.air_density_kg_m3 = kRho;
  p.rod_diameter_m = 0.004;  // rod_cd 1.2 default, no mass drag
  const Eigen::Vector3d w(4.0, 1.0, -3.0);
  QuadraticDrag drag(p, wind(w));
  const BodyKinematics body = hangingRod(0.4, 0.2);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  const Eigen::Vector3d e = body.links[0].dir_W;
  // THEN no component along the rod
  EXPECT_NEAR(acc.aero.drag_rod_W.dot(e), 0.0, 1e-15);
  // THEN F = -1/2 rho Cd D l |v_n| v_n with v_n the normal part of v_rel = -w
  const Eigen::Vector3d v_n = -w - e.dot(-w) * e;
  EXPECT_TRUE(
      acc.aero.drag_rod_W.isApprox(-0.5 * kRho * 1.2 * 0.004 * 0.2 * v_n.norm() * v_n, 1e-12));
  for (const auto& f : acc.forces) EXPECT_EQ(f.body, linkBody(0));
}

TEST(QuadraticDragTest, GivenRodSwingingInStillAir_ThenForceAndHingeMomentMatchIntegral) {
  // GIVEN a rod rotating about the hinge at 3 rad/s (v(s) = w s, normal to the rod)
  DragParams p;
  p.air_density_kg_m3 = kRho;
  p.rod_diameter_m = 0.004;
  QuadraticDrag drag(p, nullptr);
  const double l = 0.2, rate = 3.0, alpha = 0.2;
  const BodyKinematics body = hangingRod(alpha, l, rate);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  const double k = 0.5 * kRho * 1.2 * 0.004 * rate * rate;
  const Eigen::Vector3d tangent(std::cos(alpha), 0.0, std::sin(alpha));
  // THEN F = -k l^3/3 t, M_hinge = -k l^4/4 (e x t) (5-point Gauss is exact for s^2, s^3)
  EXPECT_TRUE(acc.aero.drag_rod_W.isApprox(-k * std::pow(l, 3) / 3.0 * tangent, 1e-12));
  const Eigen::Vector3d m = momentAbout(acc, body.vehicles.front().p_attachment_W, linkBody(0));
  EXPECT_TRUE(m.isApprox(-k * std::pow(l, 4) / 4.0 * body.links[0].dir_W.cross(tangent), 1e-12));
  // a single force at the midpoint would give k l^4/8 instead: the distribution matters
  EXPECT_GT(std::abs(m.y()) - k * std::pow(l, 4) / 8.0, 0.5 * k * std::pow(l, 4) / 8.0);
}

TEST(QuadraticDragTest, GivenMassDiameter_ThenRodDragActsOnExposedLengthOnly) {
  DragParams p;
  p.air_density_kg_m3 = kRho;
  p.rod_diameter_m = 0.004;
  p.mass_diameter_m = 0.06;
  p.mass_cd = 0.0;  // isolate the rod
  QuadraticDrag drag(p, wind({5.0, 0.0, 0.0}));
  const BodyKinematics body = hangingRod(0.0, 0.2);
  ForceAccumulator acc;
  drag.accumulate(0.0, body, acc);
  EXPECT_NEAR(acc.aero.drag_rod_W.x(), 0.5 * kRho * 1.2 * 0.004 * (0.2 - 0.03) * 25.0, 1e-12);
  EXPECT_EQ(acc.aero.drag_mass_W, Eigen::Vector3d::Zero());
}

TEST(QuadraticDragTest, GivenNegativeRodDiameter_ThenThrowsNamingTheField) {
  DragParams p;
  p.rod_diameter_m = -0.001;
  try {
    QuadraticDrag drag(p, nullptr);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drag.rod_diameter_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace slungsim
