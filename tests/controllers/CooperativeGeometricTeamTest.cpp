// CooperativeGeometricTeam: statics (the line tensions at rest equal the hand-solved equilibrium;
// each vehicle's thrust vector is its weight plus its line's pull), swing feedback, fail-safes.
//
// Tolerance 1e-9 N: at rest every error is zero, so each force is a few sums and products of
// O(1-10) N values and one 3 x 3 eigen solve (round-off ~1e-14 N); 1e-9 is the brief's bound,
// far below any modelling error (a missing weight term is ~6 N).

#include "controllers/CooperativeGeometricTeam.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/TeamFixtures.hpp"

namespace slungsim {
namespace {

constexpr double kTol = 1e-9;
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

/// Tensions of three vertical lines holding a level plate: sum T = m g, sum x_i T_i = 0,
/// sum y_i T_i = 0 (moments about the CoM), solved by Cramer's rule.
Eigen::Vector3d threeLineTensions(const std::vector<Eigen::Vector3d>& a, double m_g) {
  const double D = (a[1].x() * a[2].y() - a[2].x() * a[1].y()) -
                   (a[0].x() * a[2].y() - a[2].x() * a[0].y()) +
                   (a[0].x() * a[1].y() - a[1].x() * a[0].y());
  // Replacing column i of [[1 1 1]; [x]; [y]] by (m g, 0, 0) leaves m g times a 2 x 2 minor.
  const double D0 = m_g * (a[1].x() * a[2].y() - a[2].x() * a[1].y());
  const double D1 = -m_g * (a[0].x() * a[2].y() - a[2].x() * a[0].y());
  const double D2 = m_g * (a[0].x() * a[1].y() - a[1].x() * a[0].y());
  return {D0 / D, D1 / D, D2 / D};
}

struct RestResult {
  std::vector<Command> commands;
  std::vector<Eigen::Vector3d> mu, f;
};

/// Every vehicle of the team at rest at its place in the static equilibrium: the payload at
/// p_ref, level at the reference yaw, line i along `dirs[i]`, vehicle i's body z along the thrust
/// vector `expected_f[i]` the test expects.
RestResult flyAtRest(const TeamPlantModel& plant, const CooperativeGeometricGains& gains,
                     const Reference& ref, const std::vector<Eigen::Vector3d>& dirs,
                     const std::vector<Eigen::Vector3d>& expected_f) {
  CooperativeGeometricTeam law(plant, gains);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(ref.yaw_rad, kUp));
  const TeamPayloadState payload = test::restingPayload(ref.p_W, q, dirs);
  std::vector<Observation> vehicles;
  for (std::size_t i = 0; i < plant.size(); ++i) {
    const Eigen::Vector3d top =
        ref.p_W + q * plant.attachment_P_m[i] - plant.line_length_m[i] * dirs[i];
    vehicles.push_back(test::restingVehicle(
        top + plant.hinge_offset_m[i] * expected_f[i].normalized(), expected_f[i], ref.yaw_rad));
  }
  RestResult out;
  out.commands.resize(plant.size());
  law.update(vehicles, payload, ref, out.commands);
  out.mu = law.lastLineForces_W_N();
  out.f = law.lastThrustVectors_W_N();
  return out;
}

void expectThrustAlongBodyZ(const RestResult& r, const std::vector<Eigen::Vector3d>& expected_f) {
  for (std::size_t i = 0; i < expected_f.size(); ++i) {
    EXPECT_LT((r.f[i] - expected_f[i]).norm(), kTol) << "vehicle " << i;
    EXPECT_NEAR(r.commands[i].thrust_N, expected_f[i].norm(), kTol) << "vehicle " << i;
    EXPECT_LT(r.commands[i].torque_B_Nm.norm(), kTol) << "vehicle " << i;
    EXPECT_FALSE(r.commands[i].fail_safe);
  }
}

void checkTrianglePlate(const TeamPlantModel& plant) {
  const double m_g = plant.payload_mass_kg * plant.gravity_m_s2;
  const Eigen::Vector3d T = threeLineTensions(plant.attachment_P_m, m_g);
  Reference ref;
  ref.p_W = {1.0, -2.0, 3.0};
  ref.yaw_rad = 0.4;  // the plate turned: the tensions do not change
  const std::vector<Eigen::Vector3d> plumb(3, -kUp);
  std::vector<Eigen::Vector3d> expected_f;
  for (std::size_t i = 0; i < 3; ++i) {
    expected_f.push_back((plant.vehicles[i].vehicle_mass_kg * plant.gravity_m_s2 + T(i)) * kUp);
  }
  const RestResult r = flyAtRest(plant, {}, ref, plumb, expected_f);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT((r.mu[i] - T(i) * kUp).norm(), kTol) << i;
  expectThrustAlongBodyZ(r, expected_f);
}

TEST(CooperativeGeometricTeam, TrianglePlateAtRestHasTheHandSolvedTensions) {
  // GIVEN RotorTM's plate on three plumb lines, at rest at the reference (every error zero)
  // THEN mu_i = T_i e_z with T the solution of the three equilibrium equations (here mg/3 each,
  // by symmetry), and vehicle i's thrust vector is (m_i g + T_i) e_z.
  checkTrianglePlate(test::trianglePlate());
}

TEST(CooperativeGeometricTeam, TrianglePlateWithItsCentreOfMassOffCentreHasUnequalTensions) {
  // The same plate with its CoM moved 5 cm back and 3 cm right of the attachments' centroid:
  // the three tensions differ.
  TeamPlantModel plant = test::trianglePlate();
  for (Eigen::Vector3d& a : plant.attachment_P_m) a += Eigen::Vector3d(0.05, 0.03, 0.0);
  checkTrianglePlate(plant);
  const Eigen::Vector3d T = threeLineTensions(plant.attachment_P_m, 0.25 * 9.81);
  EXPECT_GT(T.maxCoeff() - T.minCoeff(), 0.1);  // the case is not the symmetric one again
}

TEST(CooperativeGeometricTeam, PointMassOnTwoSplayedLinesHasTensionMgOverTwoCosTheta) {
  // GIVEN a point mass (both attachments at the CoM) held by two vehicles whose lines lean out
  // by theta = splay_angle_rad from vertical, at rest at the reference
  // THEN |mu_i| = m g / (2 cos theta), mu_i is along the line (up toward its vehicle), and the
  // thrust vector is m_i g e_z + mu_i.
  const double theta = 0.35, m = 0.4;
  const TeamPlantModel plant = test::teamPlant({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                                               m, Eigen::Matrix3d::Identity() * 1e-4, 1.0, 0.05);
  CooperativeGeometricGains gains;
  gains.splay_angle_rad = theta;
  Reference ref;
  ref.yaw_rad = -0.7;
  // The splay directions of a point mass: evenly spread from the heading, (cos yaw, sin yaw, 0)
  // and its opposite.
  const Eigen::Vector3d o(std::cos(ref.yaw_rad), std::sin(ref.yaw_rad), 0.0);
  const double mu_norm = m * 9.81 / (2.0 * std::cos(theta));
  const std::vector<Eigen::Vector3d> mu_expected = {
      mu_norm * (std::cos(theta) * kUp + std::sin(theta) * o),
      mu_norm * (std::cos(theta) * kUp - std::sin(theta) * o)};
  std::vector<Eigen::Vector3d> dirs, expected_f;
  for (const Eigen::Vector3d& mu : mu_expected) {
    dirs.push_back(-mu.normalized());
    expected_f.push_back(plant.vehicles[0].vehicle_mass_kg * 9.81 * kUp + mu);
  }
  const RestResult r = flyAtRest(plant, gains, ref, dirs, expected_f);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(r.mu[i].norm(), mu_norm, kTol);
    EXPECT_LT((r.mu[i] - mu_expected[i]).norm(), kTol);
  }
  expectThrustAlongBodyZ(r, expected_f);
}

TEST(CooperativeGeometricTeam, SymmetricSplayTiltsEveryLineOfAnEquilateralPlateByTheSplayAngle) {
  // An equilateral plate (attachments 120 degrees apart at 0.308 m, 11 mm above the CoM): the
  // splay's outward push is already internal, so every line force leans out radially by exactly
  // splay_angle_rad, vertical part mg/3. (RotorTM's plate is only nearly equilateral: its
  // corners sit at 0.3082 m and 0.308 m, so its splay is corrected by ~1e-4 N.)
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 3; ++k) {
    corners.emplace_back(0.308 * std::cos(2 * M_PI * k / 3), 0.308 * std::sin(2 * M_PI * k / 3),
                         0.011);
  }
  const TeamPlantModel plant =
      test::teamPlant(corners, 0.25, test::trianglePlate().payload_inertia_P_kgm2, 0.5, 0.05);
  CooperativeGeometricTeam law(plant, {.splay_angle_rad = 0.25});
  const std::vector<Eigen::Vector3d> mu =
      law.lineForces_W_N(Eigen::Matrix3d::Identity(), 0.25 * 9.81 * kUp, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d radial =
        Eigen::Vector3d(plant.attachment_P_m[i].x(), plant.attachment_P_m[i].y(), 0).normalized();
    const Eigen::Vector3d expected = 0.25 * 9.81 / 3.0 * (kUp + std::tan(0.25) * radial);
    EXPECT_LT((mu[i] - expected).norm(), kTol) << i;
  }
}

}  // namespace
}  // namespace slungsim

namespace slungsim {
namespace {

TEST(CooperativeGeometricTeam, TheSplayOfAnAsymmetricPlateAddsNoWrench) {
  // RotorTM's plate with its CoM off centre, turned and tilted: the splay's outward push is not
  // internal by itself, so only its null-space part may be added; the lines still make exactly
  // the wrench asked for.
  TeamPlantModel plant = test::trianglePlate();
  for (Eigen::Vector3d& a : plant.attachment_P_m) a += Eigen::Vector3d(0.05, 0.03, 0.0);
  CooperativeGeometricTeam law(plant, {.splay_angle_rad = 0.3});
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, kUp) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d F(0.3, -0.2, 2.6), M(0.01, -0.02, 0.005);
  const std::vector<Eigen::Vector3d> mu = law.lineForces_W_N(R, F, M);
  Eigen::Vector3d sum_F = Eigen::Vector3d::Zero(), sum_M = Eigen::Vector3d::Zero();
  double lean = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    sum_F += mu[i];
    sum_M += (R * plant.attachment_P_m[i]).cross(mu[i]);
    lean += std::atan2(mu[i].head<2>().norm(), mu[i].z()) / 3.0;
  }
  EXPECT_LT((sum_F - F).norm(), kTol);
  EXPECT_LT((sum_M - M).norm(), kTol);
  EXPECT_GT(lean, 0.2);  // and the lines do lean out
}

TEST(CooperativeGeometricTeam, ThrustVectorIsLinePullWeightDirectionPdAndCentripetalTerm) {
  // GIVEN the plate exactly at the reference (F = m_0 g e_z, M = 0, no payload acceleration
  // asked for) but line 0 leaning by eps in x and turning at omega in the x-z plane
  // THEN f_0 = t (-d) + m g e_z + m L (kp_line e_d + kd_line d') + m L |d'|^2 d with, written
  // out for d = (sin eps, 0, -cos eps), d_d = -e_z, d' = omega (cos eps, 0, sin eps):
  // t = (m_0 g / 3) cos eps, e_d = d x (d x d_d) = (sin eps cos eps, 0, sin^2 eps).
  const TeamPlantModel plant = test::trianglePlate();
  const CooperativeGeometricGains k;
  CooperativeGeometricTeam law(plant, k);
  const double eps = 0.04, omega = 0.3, m = 0.6, L = 0.5, g = 9.81;
  const double se = std::sin(eps), ce = std::cos(eps);
  std::vector<Eigen::Vector3d> dirs(3, -kUp);
  dirs[0] = {se, 0.0, -ce};
  TeamPayloadState payload = test::restingPayload({0, 0, 0}, Eigen::Quaterniond::Identity(), dirs);
  payload.line_dir_rate_W[0] = omega * Eigen::Vector3d(ce, 0.0, se);
  std::vector<Observation> vehicles(3);
  std::vector<Command> commands(3);
  law.update(vehicles, payload, Reference{}, commands);
  const double t = 0.25 * g / 3.0 * ce;
  const Eigen::Vector3d expected = t * Eigen::Vector3d(-se, 0.0, ce) + m * g * kUp +
                                   m * L *
                                       (k.kp_line_1_s2 * Eigen::Vector3d(se * ce, 0.0, se * se) +
                                        k.kd_line_1_s * omega * Eigen::Vector3d(ce, 0.0, se)) +
                                   m * L * omega * omega * Eigen::Vector3d(se, 0.0, -ce);
  EXPECT_LT((law.lastThrustVectors_W_N()[0] - expected).norm(), kTol);
  // The level vehicle (body z up) is given the vertical part of f as its collective.
  EXPECT_NEAR(commands[0].thrust_N, expected.z(), kTol);
}

}  // namespace
}  // namespace slungsim
