// The team's multibody (engine/TeamModel.hpp) against closed forms: statics of two and three
// lines, the trifilar pendulum's torsional and parallel periods, conservation in free flight, and
// a slack line's snatch. "Very heavy vehicles held at hover thrust" stand for fixed supports: a
// vehicle of mass M pulled by a tension T moves with T / M, so every expected value below is
// exact up to a relative m / M (< 1e-8 with M = 1e8 kg and payloads below 1 kg). The line ends'
// weight (TeamModel::kLinkMass_kg each, at the vehicles) is shared between the line and the
// vehicle: up to kLinkMass_kg g = 1e-5 N of a tension, the tolerance kLineEndWeight_N below.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <vector>

#include "engine/TeamModel.hpp"

namespace slungsim {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 1e-3;
constexpr double kHeavy_kg = 1e8;
constexpr double kLineEndWeight_N = TeamModel::kLinkMass_kg * kG;

VehicleParams heavyVehicle() {
  VehicleParams v;
  v.mass_kg = kHeavy_kg;
  v.inertia_B_kgm2 = Eigen::Vector3d::Constant(kHeavy_kg);
  return v;
}

TeamLine lineTo(std::size_t vehicle, const Eigen::Vector3d& point_P_m, double length_m) {
  TeamLine l;
  l.vehicle = vehicle;
  l.point_P_m = point_P_m;
  l.line.length_m = length_m;
  return l;
}

/// Every vehicle's weight held by an upward force at its CoM (the rotors at hover thrust).
void holdVehicles(TeamModel& team) {
  for (std::size_t i = 0; i < team.vehicleCount(); ++i) {
    const double m = team.params().vehicles[i].mass_kg;
    team.applyForce(static_cast<int>(i), Eigen::Vector3d(0, 0, m * kG),
                    team.kinematics().vehicles[i].p_W);
  }
}

TeamBodyParams pointMassOnTwoLines(double length_m) {
  TeamBodyParams p;
  p.vehicles = {heavyVehicle(), heavyVehicle()};
  p.payload.mass_kg = 0.5;
  p.payload.inertia_P_kgm2 = Eigen::Vector3d::Constant(1e-4);
  p.payload.shape = PayloadShape::Sphere;
  p.lines = {lineTo(0, Eigen::Vector3d::Zero(), length_m),
             lineTo(1, Eigen::Vector3d::Zero(), length_m)};
  return p;
}

// GIVEN a point mass held still by two vehicles whose lines are at theta from vertical
// THEN each line pulls m g / (2 cos theta), and nothing moves
TEST(TeamModelStatics, APointMassOnTwoLinesPullsEachWithHalfItsWeightOverCosTheta) {
  for (const double theta : {0.0, 0.3, 0.7, 1.1}) {
    TeamModel team(pointMassOnTwoLines(0.8), kG, kDt);
    TeamInitialState s;
    s.line_dir_W = {Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta)),
                    Eigen::Vector3d(-std::sin(theta), 0, -std::cos(theta))};
    team.setInitialState(s);
    const Eigen::Vector3d start = team.kinematics().payload.p_W;
    for (int k = 0; k < 1000; ++k) {
      holdVehicles(team);
      team.step();
    }
    const double m = 0.5;
    const double expected = m * kG / (2.0 * std::cos(theta));
    for (double t : team.lineTensions_N()) {
      EXPECT_NEAR(t, expected, kLineEndWeight_N + 1e-8 * expected) << theta;
    }
    // the vehicles give way by T/M t^2 / 2 over the second (3e-8 m at theta = 1.1), the payload
    // by that over cos(theta)
    const double give_m = 0.5 * expected / kHeavy_kg;
    EXPECT_LT((team.kinematics().payload.p_W - start).norm(), 2 * give_m / std::cos(theta))
        << theta;
  }
}

/// RotorTM's triangular plate (issue 19): 0.25 kg, its inertia and attachments.
TeamBodyParams triangle(double length_m) {
  TeamBodyParams p;
  p.vehicles = {heavyVehicle(), heavyVehicle(), heavyVehicle()};
  p.payload.mass_kg = 0.25;
  p.payload.inertia_P_kgm2 = Eigen::Vector3d(6.01e-4, 5.89e-4, 1.076e-2);
  p.lines = {lineTo(0, Eigen::Vector3d(-0.154, -0.267, 0.011), length_m),
             lineTo(1, Eigen::Vector3d(0.308, 0, 0.011), length_m),
             lineTo(2, Eigen::Vector3d(-0.154, 0.267, 0.011), length_m)};
  return p;
}

// GIVEN the triangle hanging level on three vertical lines
// THEN the tensions solve sum T = m g and the two moment equations sum T_i x_i = sum T_i y_i = 0
TEST(TeamModelStatics, TheTrianglesTensionsSolveTheThreeEquilibriumEquations) {
  TeamModel team(triangle(0.5), kG, kDt);
  for (int k = 0; k < 500; ++k) {
    holdVehicles(team);
    team.step();
  }
  Eigen::Matrix3d A;
  Eigen::Vector3d b(0.25 * kG, 0, 0);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& a = team.params().lines[i].point_P_m;
    A.col(i) << 1.0, a.x(), a.y();
  }
  const Eigen::Vector3d expected = A.colPivHouseholderQr().solve(b);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(team.lineTensions_N()[i], expected[i], kLineEndWeight_N + 1e-8 * expected[i]) << i;
  }
}

/// The payload's yaw (about world z) from its rotation.
double yawOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

/// The mean period of `signal` from its upward zero crossings, linearly interpolated.
double periodOf(const std::vector<double>& signal, double dt) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < signal.size(); ++k) {
    if (signal[k - 1] < 0 && signal[k] >= 0) {
      crossings.push_back((static_cast<double>(k) - signal[k] / (signal[k] - signal[k - 1])) * dt);
    }
  }
  if (crossings.size() < 2) return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

/// An equilateral triangle of attachments at radius r (the trifilar pendulum's symmetry).
TeamBodyParams trifilar(double r, double length_m) {
  TeamBodyParams p = triangle(length_m);
  for (int i = 0; i < 3; ++i) {
    const double a = M_PI + 2.0 * M_PI * i / 3.0 - M_PI / 3.0;
    p.lines[i].point_P_m = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.011);
  }
  return p;
}

/// The trifilar start: vehicles above the attachments of the level, unturned payload (its CoM
/// at the origin), the payload turned by `yaw` and moved by `offset` (then lowered so that every
/// line keeps its length), the lines along the resulting geometry.
TeamInitialState trifilarStart(const TeamBodyParams& p, double yaw, const Eigen::Vector3d& offset) {
  const double L = p.lines[0].line.length_m;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // every line has the same horizontal run (the symmetric triangle): solve for the drop
  const Eigen::Vector3d a0 = p.lines[0].point_P_m;
  const Eigen::Vector3d run = R * a0 + offset - a0;
  const double drop = L - std::sqrt(L * L - run.head<2>().squaredNorm());
  TeamInitialState s;
  s.payload_p_W = offset - Eigen::Vector3d(0, 0, drop);
  s.payload_q_WP = Eigen::Quaterniond(R);
  for (const TeamLine& l : p.lines) {
    const Eigen::Vector3d vehicle = l.point_P_m + Eigen::Vector3d(0, 0, L);
    const Eigen::Vector3d attachment = s.payload_p_W + R * l.point_P_m;
    s.line_dir_W.push_back((attachment - vehicle).normalized());
    s.line_distance_m.push_back(L);  // |attachment - vehicle| by construction
  }
  return s;
}

// GIVEN the payload on three vertical lines of length L at radius r, turned by a small angle
// THEN it turns back and forth with the torsional period 2 pi sqrt(I_zz L / (m g r^2)) (0.5 %)
TEST(TeamModelTrifilar, TheSmallTorsionalPeriodIsTheClosedForm) {
  const double r = 0.308, L = 0.5;
  TeamModel team(trifilar(r, L), kG, kDt);
  team.setInitialState(trifilarStart(team.params(), 0.01, Eigen::Vector3d::Zero()));
  std::vector<double> yaw;
  for (int k = 0; k < 5000; ++k) {
    holdVehicles(team);
    team.step();
    yaw.push_back(yawOf(team.kinematics().payload.R_WB));
  }
  const double expected = 2 * M_PI * std::sqrt(1.076e-2 * L / (0.25 * kG * r * r));
  EXPECT_NEAR(periodOf(yaw, kDt), expected, 0.005 * expected);
}

// GIVEN the same payload moved sideways, every line tilted alike
// THEN it swings with the simple pendulum's period 2 pi sqrt(L / g) and stays level
TEST(TeamModelTrifilar, TheParallelSwingHasThePendulumPeriodAndStaysLevel) {
  const double L = 0.5;
  TeamModel team(trifilar(0.308, L), kG, kDt);
  team.setInitialState(trifilarStart(team.params(), 0.0, Eigen::Vector3d(0.01, 0, 0)));
  std::vector<double> x;
  double tilt = 0.0;
  for (int k = 0; k < 5000; ++k) {
    holdVehicles(team);
    team.step();
    x.push_back(team.kinematics().payload.p_W.x());
    tilt = std::max(tilt, std::acos(std::min(1.0, team.kinematics().payload.R_WB(2, 2))));
  }
  const double expected = 2 * M_PI * std::sqrt(L / kG);
  EXPECT_NEAR(periodOf(x, kDt), expected, 0.005 * expected);
  EXPECT_LT(tilt, 1e-6);
}

/// The triangle carried by three 0.6 kg vehicles on elastic, undamped lines (conservative).
TeamBodyParams freeTeam() {
  TeamBodyParams p = triangle(0.5);
  for (VehicleParams& v : p.vehicles) v = VehicleParams{};
  for (TeamLine& l : p.lines) {
    l.line.stiffness_EA_N = 200.0;
    l.point_B_m = Eigen::Vector3d(0.01, -0.02, -0.03);  // off the CoM: lines turn the vehicles
  }
  return p;
}

struct Drift {
  double energy = 0, linear = 0, angular = 0;  ///< largest relative deviation over the run
};

/// Tumbles the free team for 1 s without gravity or rotors from one fixed random start.
Drift tumble(double dt) {
  TeamModel team(freeTeam(), 0.0, dt);
  TeamInitialState s;
  s.payload_w_W = Eigen::Vector3d(0.7, -0.4, 1.5);
  s.payload_v_W = Eigen::Vector3d(0.3, 0.1, -0.2);
  team.setInitialState(s);
  MultibodyState state = team.state();
  std::srand(7);
  for (double& qd : state.joint_velocities) qd = 0.5 * (std::rand() / double(RAND_MAX) - 0.5);
  team.setState(state);
  const double e0 = team.mechanicalEnergy_J();
  const Eigen::Vector3d p0 = team.linearMomentum_W(), h0 = team.angularMomentum_W();
  Drift d;
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 0; k < steps; ++k) {
    team.step();
    d.energy = std::max(d.energy, std::abs(team.mechanicalEnergy_J() - e0) / e0);
    d.linear = std::max(d.linear, (team.linearMomentum_W() - p0).norm() / p0.norm());
    d.angular = std::max(d.angular, (team.angularMomentum_W() - h0).norm() / h0.norm());
  }
  return d;
}

// GIVEN g = 0 and the rotors off, a tumbling team on elastic lines
// THEN energy and momentum are conserved to the integrator's order: Bullet's semi-implicit Euler
// is first order, so each halving of dt halves every drift (measured over 1 s at 1, 0.5 and
// 0.25 ms: energy 1.24 %, 0.58 %, 0.30 %; linear momentum 3.2 %, 1.4 %, 0.78 %; angular 1.8 %,
// 0.98 %, 0.50 %, of a fast tumble whose lines' axial mode is at 75 rad/s)
TEST(TeamModelConservation, ATumblingTeamConservesEnergyAndMomentumToFirstOrder) {
  const Drift d1 = tumble(1e-3), d2 = tumble(5e-4), d4 = tumble(2.5e-4);
  for (const auto& [coarse, fine] : {std::pair{d1, d2}, std::pair{d2, d4}}) {
    EXPECT_NEAR(fine.energy / coarse.energy, 0.5, 0.1);
    EXPECT_NEAR(fine.linear / coarse.linear, 0.5, 0.1);
    EXPECT_NEAR(fine.angular / coarse.angular, 0.5, 0.1);
  }
  EXPECT_LT(d4.energy, 5e-3);
}

// GIVEN a point mass falling away from two vehicles at rest, its vertical lines slack
// WHEN the lines jerk taut
// THEN the tensions never go negative, momentum is the same before and after, the snatch is
// perfectly inelastic (everything moves on at p / m_total, the energy left p^2 / (2 m_total)) and
// the snatch step's tension is the impulse that stops the relative motion, m_vehicle v' / dt
TEST(TeamModelSlack, ASnatchConservesMomentumAndEndsInTheCommonVelocity) {
  TeamBodyParams p = pointMassOnTwoLines(0.5);
  for (VehicleParams& v : p.vehicles) v = VehicleParams{};
  TeamModel team(p, 0.0, kDt);
  TeamInitialState s;
  s.line_distance_m = {0.45, 0.45};
  team.setInitialState(s);
  MultibodyState state = team.state();
  state.base_velocity_W_m_s = Eigen::Vector3d(0, 0, -1.0);
  for (int line = 0; line < 2; ++line)
    state.joint_velocities[7 * line + 3] = 1.0;  // vehicles still
  team.setState(state);
  const Eigen::Vector3d p0 = team.linearMomentum_W();
  double peak_N = 0.0;
  for (int k = 0; k < 200; ++k) {
    team.step();
    for (double t : team.lineTensions_N()) {
      EXPECT_GE(t, 0.0);
      peak_N = std::max(peak_N, t);
    }
  }
  const double m_total = team.totalMass_kg();
  const Eigen::Vector3d v_common = p0 / m_total;
  EXPECT_LT((team.linearMomentum_W() - p0).norm(), 1e-12);
  EXPECT_NEAR(team.mechanicalEnergy_J(), 0.5 * p0.squaredNorm() / m_total, 1e-12);
  for (const TeamKinematics::Body& v : team.kinematics().vehicles) {
    EXPECT_LT((v.v_W - v_common).norm(), 1e-12);
  }
  // each line stopped its vehicle's (and line end's) relative motion in one step
  const double expected_N = (0.6 + TeamModel::kLinkMass_kg) * -v_common.z() / kDt;
  EXPECT_NEAR(peak_N, expected_N, 1e-9 * expected_N);
}

}  // namespace
}  // namespace slungsim
