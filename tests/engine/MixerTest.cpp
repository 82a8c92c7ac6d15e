#include "engine/Mixer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/MixerChecks.hpp"

namespace slungsim {
namespace {

RotorParams rotors() {
  RotorParams r;
  r.arm_length_m = 0.16;
  r.max_thrust_N = 4.0;
  r.yaw_moment_per_thrust_m = 0.016;
  return r;
}

TEST(Mixer, MatchesThePapersPlusLayoutEquations) {
  // GIVEN rotor forces f1..f4, THEN u = sum f, tau_roll = (f1-f2) d, tau_pitch = (f3-f4) d
  const Mixer mixer(rotors());
  const Command c = mixer.wrench({1.0, 2.0, 3.0, 0.5});
  EXPECT_DOUBLE_EQ(c.thrust_N, 6.5);
  EXPECT_DOUBLE_EQ(c.torque_B_Nm.x(), (1.0 - 2.0) * 0.16);
  EXPECT_DOUBLE_EQ(c.torque_B_Nm.y(), (3.0 - 0.5) * 0.16);
  EXPECT_DOUBLE_EQ(c.torque_B_Nm.z(), 0.016 * (1.0 + 2.0 - 3.0 - 0.5));
}

TEST(Mixer, TorqueFromRotorPositionsEqualsTheMixerMap) {
  // The pitch torque of a +z force at the rotor positions, r x f, must equal (f3 - f4) d:
  // positive pitch torque (about +y) comes from the rear rotor (-x).
  const auto g = rotorGeometry(rotors());
  const Eigen::Vector3d f(0, 0, 1.0);
  EXPECT_NEAR(g[2].position_B_m.cross(f).y(), 0.16, 1e-15);
  EXPECT_NEAR(g[3].position_B_m.cross(f).y(), -0.16, 1e-15);
  EXPECT_NEAR(g[0].position_B_m.cross(f).x(), 0.16, 1e-15);
  EXPECT_NEAR(g[1].position_B_m.cross(f).x(), -0.16, 1e-15);
}

TEST(Mixer, InvertsFeasibleCommandsExactly) {
  const Mixer mixer(rotors());
  Command c;
  c.thrust_N = 6.867;
  c.torque_B_Nm = {0.05, -0.08, 0.01};
  const Command back = mixer.wrench(mixer.rotorForces_N(c));
  EXPECT_NEAR(back.thrust_N, c.thrust_N, 1e-12);
  EXPECT_LT((back.torque_B_Nm - c.torque_B_Nm).norm(), 1e-12);
}

TEST(Mixer, GivesUpYawBeforeRollAndPitchWhenSaturated) {
  // GIVEN a yaw request that cannot be met together with thrust and pitch
  // THEN thrust and pitch are kept, every rotor within its range, yaw reduced but not reversed
  const Command back = testing::expectSaturationKeepsThrustAndPitchDropsYaw(Mixer(rotors()));
  EXPECT_GE(back.torque_B_Nm.z(), 0.0);
}

TEST(Mixer, ScalesRollAndPitchTogetherKeepingThrustWhenTheyCannotFit) {
  // GIVEN the sliding-mode law's largest pitch request (1.53 pi/2 = 2.4 N m) at hover thrust,
  // far beyond the 0.55 N m that four 4 N rotors can give around 6.87 N
  const Mixer mixer(rotors());
  Command c;
  c.thrust_N = 6.867;
  c.torque_B_Nm = {0.1, 2.4, 0.05};
  const Command back = mixer.wrench(mixer.rotorForces_N(c));
  // THEN the thrust is kept, the torque keeps its roll:pitch direction and is as large as fits
  EXPECT_NEAR(back.thrust_N, 6.867, 1e-9);
  EXPECT_NEAR(back.torque_B_Nm.x() / back.torque_B_Nm.y(), 0.1 / 2.4, 1e-6);
  EXPECT_NEAR(back.torque_B_Nm.y(), 0.5 * 6.867 * 0.16, 1e-6);  // f4 = 0, f3 = u/2
  EXPECT_NEAR(back.torque_B_Nm.z(), 0.0, 1e-12);
}

TEST(Mixer, ClipsInfeasibleThrustAndIgnoresNaN) {
  const Mixer mixer(rotors());
  Command huge;
  huge.thrust_N = 100.0;
  for (double v : mixer.rotorForces_N(huge)) EXPECT_DOUBLE_EQ(v, 4.0);
  Command bad;
  bad.thrust_N = std::nan("");
  bad.torque_B_Nm = {std::nan(""), 0, 0};
  for (double v : mixer.rotorForces_N(bad)) EXPECT_DOUBLE_EQ(v, 0.0);
}

}  // namespace
}  // namespace slungsim
