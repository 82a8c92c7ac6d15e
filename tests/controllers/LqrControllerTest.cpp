// Unit tests of the LQR controllers "lqr" and "lqr-no-alpha" (controllers/LqrController.*).

#include "controllers/LqrController.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <vector>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/LqrDesign.hpp"
#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

LqrGains variant(bool use_alpha) {
  LqrGains g;
  g.use_alpha = use_alpha;
  return g;
}

class LqrControllerTest : public ::testing::TestWithParam<bool> {};

TEST_P(LqrControllerTest, BehindTargetGetsPositivePitchTorque) {
  // GIVEN a level vehicle at rest 1 m behind its target
  LqrController c(nominalPlant(), variant(GetParam()));
  // WHEN updated, THEN the pitch torque is positive (pitch forward), and negative when ahead
  EXPECT_GT(c.update(levelAt(1.0, 5.0), setpoint(2.0, 5.0)).torque_B_Nm.y(), 0.0);
  EXPECT_LT(c.update(levelAt(3.0, 5.0), setpoint(2.0, 5.0)).torque_B_Nm.y(), 0.0);
}

TEST_P(LqrControllerTest, LateralMirrorRollsTowardTheTarget) {
  // GIVEN the target 1 m to the left (+y), THEN the roll torque is negative (negative roll
  //       tilts the thrust toward +y), and no pitch torque
  LqrController c(nominalPlant(), variant(GetParam()));
  Reference r = setpoint(2.0, 5.0);
  r.p_W.y() = 1.0;
  const Command cmd = c.update(levelAt(2.0, 5.0), r);
  EXPECT_LT(cmd.torque_B_Nm.x(), 0.0);
  EXPECT_NEAR(cmd.torque_B_Nm.y(), 0.0, 1e-12);
}

TEST_P(LqrControllerTest, BelowTargetThrustsAboveHover) {
  const PlantModel plant = nominalPlant();
  LqrController c(plant, variant(GetParam()));
  EXPECT_GT(c.update(levelAt(2.0, 4.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
  EXPECT_LT(c.update(levelAt(2.0, 6.0), setpoint(2.0, 5.0)).thrust_N, hoverThrust_N(plant));
}

TEST_P(LqrControllerTest, HugeErrorsStaySaturated) {
  const PlantModel plant = nominalPlant();
  LqrController c(plant, variant(GetParam()));
  for (const double sign : {-1.0, 1.0}) {
    Observation o = levelAt(sign * 1e6, -sign * 1e6);
    o.p_W.y() = sign * 1e6;
    o.v_W = {sign * 1e3, -sign * 1e3, sign * 1e3};
    o.alpha_rad = sign * 0.7;
    const Command cmd = c.update(o, setpoint(0.0, 0.0));
    // THEN thrust in [0, 4 f_max], |torque| <= f_max d
    EXPECT_GE(cmd.thrust_N, 0.0);
    EXPECT_LE(cmd.thrust_N, 4.0 * plant.max_rotor_thrust_N);
    EXPECT_LE(cmd.torque_B_Nm.head<2>().cwiseAbs().maxCoeff(),
              plant.max_rotor_thrust_N * plant.arm_length_m + 1e-12);
  }
}

TEST_P(LqrControllerTest, NaNInputGivesHover) {
  const PlantModel plant = nominalPlant();
  LqrController c(plant, variant(GetParam()));
  const Command cmd = c.update(withNaN(levelAt(1.0, 4.0)), setpoint(2.0, 5.0));
  EXPECT_DOUBLE_EQ(cmd.thrust_N, hoverThrust_N(plant));
  EXPECT_EQ(cmd.torque_B_Nm, Eigen::Vector3d::Zero());
  EXPECT_TRUE(cmd.fail_safe);  // one fail-safe event, reported to the run
  EXPECT_FALSE(c.update(levelAt(1.0, 4.0), setpoint(2.0, 5.0)).fail_safe);
}

TEST_P(LqrControllerTest, ResetGivesFreshOutput) {
  const PlantModel plant = nominalPlant();
  LqrController used(plant, variant(GetParam())), fresh(plant, variant(GetParam()));
  Observation o = levelAt(1.0, 4.0);
  o.alpha_rad = 0.1;
  for (int i = 0; i < 50; ++i) used.update(o, setpoint(2.0, 5.0));
  used.reset();
  const Command a = used.update(o, setpoint(2.0, 5.0));
  const Command b = fresh.update(o, setpoint(2.0, 5.0));
  EXPECT_DOUBLE_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
}

TEST_P(LqrControllerTest, GainIsComputedFromThePlant) {
  // GIVEN two plants differing only in rod length (and, separately, in pitch inertia)
  PlantModel long_rod = nominalPlant();
  long_rod.rod_length_m = 0.4;
  PlantModel heavy = nominalPlant();
  heavy.inertia_B_kgm2.y() = 0.015;
  LqrController nominal(nominalPlant(), variant(GetParam()));
  // THEN the slung variant's K changes with the rod length (K is computed, not typed) ...
  if (GetParam()) {
    EXPECT_GT((LqrController(long_rod, variant(true)).pitchGain() - nominal.pitchGain()).norm(),
              1e-3 * nominal.pitchGain().norm());
  }
  // ... and both change with the inertia, while the roll design is unaffected by J_y
  const LqrController h(heavy, variant(GetParam()));
  EXPECT_GT((h.pitchGain() - nominal.pitchGain()).norm(), 1e-3 * nominal.pitchGain().norm());
  EXPECT_LT((h.rollGain() - nominal.rollGain()).norm(), 1e-12 * nominal.rollGain().norm());
}

// --- An independent design of the same LQR (no project design code) -----------------------------
// The plant: the planar reference model (tests/support/PlanarSlungModel.hpp, its own Lagrangian)
// linearised about hover (u0 = (M+m) g) by central differences; the lumped variant is the same
// model with the payload's mass in the vehicle. The ZOH: the power series of exp(A dt) and of
// int_0^dt exp(A s) ds B. The DARE: the Riccati difference equation iterated from P = Q to its
// fixed point (value iteration, linearly convergent), not the implementation's doubling.

using Matrix = Eigen::MatrixXd;

/// d(state)/dt of the planar model at hover + (dx, du): the 8 states, inputs (du, tau).
Eigen::Matrix<double, 8, 1> hoverDerivative(const PlanarParams& p,
                                            const Eigen::Matrix<double, 8, 1>& dx,
                                            const Eigen::Vector2d& du) {
  PlanarInputs in;
  in.thrust_N = (p.vehicle_mass_kg + p.payload_mass_kg) * p.gravity_m_s2 + du(0);
  in.torque_Nm = du(1);
  return planarDerivative(p, dx, in);
}

/// (A, B) of the planar model about hover by central differences with step h. The error of a
/// central difference is h^2/6 f''' (relative 1.7e-11 at h = 1e-5 for the sin/cos terms) plus
/// round-off eps |f| / h (~1e-10 for |f| ~ 10): ~1e-10 per entry.
LinearModel independentLinearModel(const PlanarParams& p, const std::vector<int>& states) {
  const double h = 1e-5;
  const int n = static_cast<int>(states.size());
  LinearModel m{Matrix::Zero(n, n), Matrix::Zero(n, 2)};
  using State = Eigen::Matrix<double, 8, 1>;
  auto column = [&](const State& plus, const State& minus, Matrix& into, int col) {
    for (int r = 0; r < n; ++r) into(r, col) = (plus(states[r]) - minus(states[r])) / (2 * h);
  };
  for (int c = 0; c < n; ++c) {
    State dx = State::Zero();
    dx(states[c]) = h;
    column(hoverDerivative(p, dx, Eigen::Vector2d::Zero()),
           hoverDerivative(p, -dx, Eigen::Vector2d::Zero()), m.A, c);
  }
  for (int c = 0; c < 2; ++c) {
    Eigen::Vector2d du = Eigen::Vector2d::Zero();
    du(c) = h;
    column(hoverDerivative(p, State::Zero(), du), hoverDerivative(p, State::Zero(), -du), m.B, c);
  }
  return m;
}

/// A_d = sum (A dt)^k / k!, B_d = sum A^k dt^(k+1) / (k+1)! B, summed until a term is below
/// 1e-17 of the sum (||A dt|| ~ 0.3 here: ~25 terms).
LinearModel seriesZoh(const LinearModel& c, double dt) {
  const Eigen::Index n = c.A.rows();
  Matrix Ad = Matrix::Identity(n, n), integral = Matrix::Identity(n, n) * dt;
  Matrix term = Matrix::Identity(n, n);  // (A dt)^k / k!
  for (int k = 1; k < 60; ++k) {
    term = term * c.A * dt / k;
    Ad += term;
    integral += term * dt / (k + 1);
    if (term.norm() < 1e-17 * Ad.norm()) break;
  }
  return {Ad, integral * c.B};
}

struct ValueIterationLqr {
  Matrix K;
  int iterations = 0;
};

/// P <- Q + A^T P A - A^T P B (R + B^T P B)^-1 B^T P A from P = Q until the relative change of a
/// step is below 1e-15.
ValueIterationLqr valueIterationLqr(const LinearModel& d, const Matrix& Q, const Matrix& R) {
  Matrix P = Q;
  ValueIterationLqr out;
  for (out.iterations = 1; out.iterations < 1000000; ++out.iterations) {
    const Matrix S = R + d.B.transpose() * P * d.B;
    const Matrix K = S.ldlt().solve(d.B.transpose() * P * d.A);
    Matrix next = Q + d.A.transpose() * P * (d.A - d.B * K);
    next = 0.5 * (next + next.transpose());
    const double change = (next - P).norm() / next.norm();
    P = next;
    if (change < 1e-15) break;
  }
  out.K = (R + d.B.transpose() * P * d.B).ldlt().solve(d.B.transpose() * P * d.A);
  return out;
}

TEST_P(LqrControllerTest, GainIsTheDiscreteLqrOfTheIndependentPlanarModel) {
  // GIVEN the nominal plant (M 0.6, m 0.1, l 0.2, J_y 0.0075, 250 Hz) and the default weights,
  //       written out here from LqrGains' documented defaults (Q in state order, R = (r_du, r_tau))
  const bool slung = GetParam();
  PlanarParams p;
  std::vector<int> states = {0, 1, 2, 3, 4, 5, 6, 7};
  Eigen::VectorXd q(8);
  q << 4, 4, 10, 1, 1, 1, 0.1, 0.1;
  if (!slung) {  // the lumped design: the payload in the vehicle, no alpha states
    p.vehicle_mass_kg = 0.7;
    p.payload_mass_kg = 0.0;
    states = {0, 1, 2, 4, 5, 6};
    q.resize(6);
    q << 4, 4, 10, 1, 1, 0.1;
  }
  const Matrix Q = q.asDiagonal(), R = Eigen::Vector2d(1.0, 10.0).asDiagonal();
  // WHEN designed independently
  const LinearModel d = seriesZoh(independentLinearModel(p, states), 0.004);
  const ValueIterationLqr reference = valueIterationLqr(d, Q, R);
  const LqrController controller(nominalPlant(), variant(slung));
  const double error = (reference.K - controller.pitchGain()).norm() / reference.K.norm();
  std::printf("%s: ||K - K_independent|| / ||K|| = %.2e (%d Riccati iterations)\n",
              slung ? "lqr" : "lqr-no-alpha", error, reference.iterations);
  // THEN the controller's gain is that LQR. The reference's own error: the central differences'
  // round-off, eps |f| / (2h) ~ 1e-16 x 7 N / 2e-5 ~ 4e-11 absolute on entries of size 1..60
  // (truncation h^2/6 ~ 2e-11 relative), i.e. ~1e-11 relative, passed through the DARE about 1:1;
  // the value iteration's stop adds 1e-15 / (1 - rho^2) ~ 1e-13 (rho^2 ~ 0.988, from its 2.8e3
  // iterations to a 1e-15 step). Measured 8.3e-12 (lqr) and 8.4e-12 (lqr-no-alpha); the bound is
  // 6x that. (A model error of 1e-6 in one entry moves K by ~1e-7.)
  EXPECT_LT(error, 5e-11);
  // AND its closed loop on the independent model is stable
  const Eigen::VectorXcd poles = (d.A - d.B * controller.pitchGain()).eigenvalues();
  for (const auto& pole : poles) EXPECT_LT(std::abs(pole), 1.0);
}

TEST_P(LqrControllerTest, TiltSetPointIsLimited) {
  // GIVEN an 8 m/s velocity error (the abrupt stop): unbounded, the law would ask for ~2 rad
  //       (velocity clamp widened so that the tilt limit, not the velocity clamp, binds)
  LqrGains g = variant(GetParam());
  g.max_velocity_error_m_s = 100.0;
  LqrController c(nominalPlant(), g);
  Observation o = levelAt(2.0, 5.0);
  o.v_W.x() = 8.0;
  // WHEN already pitched back at the tilt limit, at rest in attitude
  o.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-g.max_tilt_rad, Eigen::Vector3d::UnitY()));
  // THEN the torque law holds that attitude instead of pitching further back
  EXPECT_NEAR(c.update(o, setpoint(2.0, 5.0)).torque_B_Nm.y(), 0.0, 1e-9);
  // AND beyond the limit it pitches forward again
  o.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-g.max_tilt_rad - 0.2, Eigen::Vector3d::UnitY()));
  EXPECT_GT(c.update(o, setpoint(2.0, 5.0)).torque_B_Nm.y(), 0.0);
}

TEST_P(LqrControllerTest, CollectiveLeavesTorqueHeadroom) {
  // GIVEN far below the target, falling fast and with a pitch error (thrust and torque demanded)
  const PlantModel plant = nominalPlant();
  LqrController c(plant, variant(GetParam()));
  Observation o = levelAt(2.0, -100.0);
  o.v_W.z() = -30.0;
  o.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitY()));
  const Command cmd = c.update(o, setpoint(2.0, 5.0));
  // THEN the rotor carrying the differential torque is not pushed past f_max
  const double tau = std::abs(cmd.torque_B_Nm.y());
  EXPECT_GT(tau, 0.0);
  EXPECT_LE(cmd.thrust_N / 4.0 + tau / (2.0 * plant.arm_length_m), plant.max_rotor_thrust_N + 1e-9);
}

TEST(LqrControllerAlphaTest, RodAngleIsTakenInTheHeadingFrame) {
  // GIVEN the vehicle yawed by +90 deg and the rod swung toward world +y (beta > 0), i.e.
  //       toward the vehicle's heading
  LqrController c(nominalPlant(), variant(true));
  Observation yawed = levelAt(2.0, 5.0);
  yawed.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  yawed.beta_rad = 0.2;
  Reference r = setpoint(2.0, 5.0);
  r.yaw_rad = M_PI / 2;
  // AND the same swing forward (alpha > 0) at zero yaw
  Observation level = levelAt(2.0, 5.0);
  level.alpha_rad = 0.2;
  // THEN the pitch torque is the same (the swing is longitudinal in the heading frame)
  EXPECT_NEAR(c.update(yawed, r).torque_B_Nm.y(),
              c.update(level, setpoint(2.0, 5.0)).torque_B_Nm.y(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Variants, LqrControllerTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "WithAlpha" : "NoAlpha"; });

TEST(LqrControllerAlphaTest, NoAlphaGainStabilisesTheTrueSlungLinearisation) {
  // GIVEN the lumped-payload gain applied to the true (slung) linear model at 250 Hz
  LqrController c(nominalPlant(), variant(false));
  const LinearModel slung =
      discretizeZoh(planarSlungLinearModel(0.6, 0.1, 0.2, 0.0075, 9.81), 0.004);
  Eigen::MatrixXd K8 = Eigen::MatrixXd::Zero(2, 8);
  const int columns[6] = {0, 1, 2, 4, 5, 6};  // alpha, alphadot get no feedback
  for (int i = 0; i < 6; ++i) K8.col(columns[i]) = c.pitchGain().col(i);
  // THEN every closed-loop eigenvalue is inside the unit circle (the default weights keep the
  //      attitude loop fast enough not to pump the swing; slow attitude weights do not)
  const Eigen::VectorXcd ev = (slung.A - slung.B * K8).eigenvalues();
  for (const auto& e : ev) EXPECT_LT(std::abs(e), 1.0);
}

TEST(LqrControllerAlphaTest, RegistryNamesAndGains) {
  const auto& r = ControllerRegistry::builtIn();
  EXPECT_EQ(r.make("lqr", "", {}, nominalPlant())->name(), "lqr");
  EXPECT_EQ(r.make("lqr-no-alpha", "", {}, nominalPlant())->name(), "lqr-no-alpha");
  EXPECT_THROW(r.make("lqr-no-alpha", "", {{"q_alpha_1_rad2", 1.0}}, nominalPlant()),
               std::invalid_argument);
  EXPECT_THROW(r.make("lqr", "", {{"r_torque_1_N2m2", 0.0}}, nominalPlant()),
               std::invalid_argument);
}

}  // namespace
}  // namespace slungsim::test
