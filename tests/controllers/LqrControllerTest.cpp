// Unit tests of the LQR controllers "lqr" and "lqr-no-alpha" (controllers/LqrController.*).

#include "controllers/LqrController.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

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
  // AND K matches a direct design with the same weights (so the controller uses the DARE gain)
  const LinearModel model = GetParam() ? planarSlungLinearModel(0.6, 0.1, 0.2, 0.0075, 9.81)
                                       : planarLumpedLinearModel(0.7, 0.0075, 9.81);
  const DiscreteLqr d = designDiscreteLqr(model, lqrStateWeights(variant(GetParam())),
                                          lqrInputWeights(variant(GetParam())), 0.004);
  EXPECT_LT((d.K - nominal.pitchGain()).norm(), 1e-12 * d.K.norm());
  EXPECT_LT(d.relative_residual, 1e-8);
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
