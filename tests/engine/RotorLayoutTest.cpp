// Rotor layouts as data (RotorParams::arms): the "x" layout's effectiveness matrix against its
// closed form, allocation o wrench = identity for any layout, the "+" closed form equal to the
// numerical inverse, the yaw reaction's sign in the physics, and a singular layout rejected.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "engine/Mixer.hpp"
#include "engine/VehicleModel.hpp"
#include "support/MixerChecks.hpp"

namespace slungsim {
namespace {

constexpr double kD = 0.16, kK = 0.016;

RotorParams layout(const std::array<RotorArm, 4>& arms) {
  RotorParams r;
  r.arm_length_m = kD;
  r.yaw_moment_per_thrust_m = kK;
  r.max_thrust_N = 4.0;
  r.arms = arms;
  return r;
}

TEST(RotorLayout, TheXLayoutsEffectivenessMatrixIsItsClosedForm) {
  // GIVEN arm d at 45 deg: rotor 1 rear left, 2 front right, 3 rear right, 4 front left, with
  // rotors 1 and 2 clockwise. tau = r x (0, 0, f) = (y f, -x f) plus the reaction k f (cw: +):
  //   u = f1+f2+f3+f4,  tau_roll = d/sqrt2 (f1 - f2 - f3 + f4),
  //   tau_pitch = d/sqrt2 (f1 - f2 + f3 - f4),  tau_yaw = k (f1 + f2 - f3 - f4)
  const Mixer mixer(layout(xLayout()));
  const double a = kD / std::sqrt(2.0);
  Eigen::Matrix4d expected;
  expected << 1, 1, 1, 1,  //
      a, -a, -a, a,        //
      a, -a, a, -a,        //
      kK, kK, -kK, -kK;
  EXPECT_LT((mixer.effectiveness() - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_FALSE(mixer.isPlusLayout());
  const Command c = mixer.wrench({1.0, 2.0, 3.0, 0.5});
  EXPECT_NEAR(c.torque_B_Nm.x(), a * (1.0 - 2.0 - 3.0 + 0.5), 1e-15);
  EXPECT_NEAR(c.torque_B_Nm.y(), a * (1.0 - 2.0 + 3.0 - 0.5), 1e-15);
}

TEST(RotorLayout, AllocationThenWrenchIsTheIdentityForEveryLayout) {
  // GIVEN the "+", the "x" and an irregular layout (uneven arms and angles, one tilted rotor)
  std::array<RotorArm, 4> odd = xLayout();
  odd[0].angle_rad = 2.0;
  odd[1].length_m = 0.2;
  odd[2].angle_rad = -2.5;
  odd[3].thrust_axis_B = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  for (const auto& arms : {plusLayout(), xLayout(), odd}) {
    const Mixer mixer(layout(arms));
    // THEN E^-1 E = I, and a feasible command comes back from its rotor forces
    EXPECT_LT((mixer.allocation() * mixer.effectiveness() - Eigen::Matrix4d::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
    Command c;
    c.thrust_N = 7.0;
    c.torque_B_Nm = {0.03, -0.05, 0.004};
    const Command back = mixer.wrench(mixer.rotorForces_N(c));
    EXPECT_NEAR(back.thrust_N, c.thrust_N, 1e-12);
    EXPECT_LT((back.torque_B_Nm - c.torque_B_Nm).norm(), 1e-12);
  }
}

TEST(RotorLayout, ThePlusClosedFormEqualsTheNumericalInverse) {
  const Mixer mixer(layout(plusLayout()));
  ASSERT_TRUE(mixer.isPlusLayout());
  // the exact arm positions: no cos(pi/2) residue
  EXPECT_EQ(mixer.rotors()[0].position_B_m, Eigen::Vector3d(0, kD, 0));
  EXPECT_EQ(mixer.rotors()[2].position_B_m, Eigen::Vector3d(-kD, 0, 0));
  Command c;
  c.thrust_N = 6.0;
  c.torque_B_Nm = {0.05, -0.08, 0.01};
  const auto f = mixer.rotorForces_N(c);
  const Eigen::Vector4d numeric = mixer.allocation() * Eigen::Vector4d(6.0, 0.05, -0.08, 0.01);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f[i], numeric[i], 1e-14);
}

TEST(RotorLayout, SaturationOnTheXFrameKeepsThrustAndDropsYawFirst) {
  testing::expectSaturationKeepsThrustAndPitchDropsYaw(Mixer(layout(xLayout())));
}

TEST(RotorLayout, ACounterClockwiseRotorYawsTheBodyClockwise) {
  // GIVEN the x frame without gravity, only rotor 3 (counter-clockwise seen from above) at 1 N
  VehicleParams v;
  v.rotors = layout(xLayout());
  VehicleModel model(v, PayloadParams{}, 0.0, 1e-3);
  InitialState still;
  still.p_W_m = {0, 0, 10};
  still.pitch_rad = 0.0;
  still.alpha_rad = 0.0;
  model.setInitialState(still);
  model.applyRotorForces({0.0, 0.0, 1.0, 0.0});
  model.step();
  // THEN the reaction -k f about z gives r_dot = -k f / Izz over the step (the vehicle + rod
  // about z: the massless rod with a point mass on the axis adds no z inertia)
  const double r_dot = model.kinematics().vehicles.front().w_B.z() / 1e-3;
  EXPECT_NEAR(r_dot, -kK * 1.0 / v.inertia_B_kgm2.z(), 1e-6);
  // and its arm at -135 deg (x = y = -d/sqrt2) rolls it right (-x torque) and pitches it up (+y)
  EXPECT_LT(model.kinematics().vehicles.front().w_B.x(), 0.0);
  EXPECT_GT(model.kinematics().vehicles.front().w_B.y(), 0.0);
}

TEST(RotorLayout, ALayoutThatCannotYawIsRejected) {
  // all four rotors spinning the same way: the yaw row is k (f1+f2+f3+f4), parallel to thrust
  std::array<RotorArm, 4> same = plusLayout();
  for (RotorArm& a : same) a.spin = +1;
  EXPECT_THROW(Mixer{layout(same)}, std::invalid_argument);
  std::array<RotorArm, 4> bad_axis = plusLayout();
  bad_axis[1].thrust_axis_B = {0, 0, -1};
  EXPECT_THROW(Mixer{layout(bad_axis)}, std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
