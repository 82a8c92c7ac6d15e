// CooperativeGeometricTeam: the swing feedback term, fail-safes on non-finite input, size checks,
// clone() and reset().

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/CooperativeGeometricTeam.hpp"
#include "controllers/TeamFixtures.hpp"

namespace slungsim {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

struct Team {
  TeamPlantModel plant = test::trianglePlate();
  TeamPayloadState payload;
  std::vector<Observation> vehicles;
  std::vector<Command> commands = std::vector<Command>(3);
  Reference ref;

  /// At rest at the reference with every line leaning by `lean_rad` toward +x (the payload swung
  /// forward relative to the formation).
  explicit Team(double lean_rad = 0.0) {
    const Eigen::Vector3d d(std::sin(lean_rad), 0.0, -std::cos(lean_rad));
    payload = test::restingPayload(ref.p_W, Eigen::Quaterniond::Identity(),
                                   std::vector<Eigen::Vector3d>(3, d));
    for (std::size_t i = 0; i < 3; ++i) {
      vehicles.push_back(test::restingVehicle(plant.attachment_P_m[i] - 0.5 * d, kUp, 0.0));
    }
  }
};

TEST(CooperativeGeometricTeam, SwingFeedbackShiftsThePayloadReferenceAsAlphaDoesTheVehicles) {
  // GIVEN every line leaning by eps toward +x (lines plumb at rest, splay 0), so the swing is
  // sigma = (sin eps, 0, 0), and the payload exactly at the reference
  // WHEN one update runs with k_s
  // THEN v_d = k_s sigma and p_d = k_s sigma dt, so the payload force asks
  // F_x = m_0 (kd k_s sigma + kp k_s sigma dt); without feedback F_x = 0 and sigma is the same.
  const double eps = 0.05, k_s = 0.7;
  for (double gain : {0.0, k_s}) {
    Team team(eps);
    CooperativeGeometricGains gains;
    gains.swing_feedback_m_s_rad = gain;
    CooperativeGeometricTeam law(team.plant, gains);
    law.update(team.vehicles, team.payload, team.ref, team.commands);
    const double sigma = std::sin(eps);
    EXPECT_NEAR(law.lastSwing_rad().x(), sigma, 1e-15);
    EXPECT_NEAR(law.lastSwing_rad().y(), 0.0, 1e-15);
    const double expected_F_x =
        0.25 * (gains.kd_vel_1_s * gain * sigma + gains.kp_pos_1_s2 * gain * sigma * 0.004);
    // O(1e-1) N from a handful of products: round-off ~1e-16 N.
    EXPECT_NEAR(law.lastForce_W_N().x(), expected_F_x, 1e-14) << "k_s = " << gain;
    EXPECT_NEAR(law.swingIntegral_rad_s().x(), sigma * 0.004, 1e-15);
  }
}

TEST(CooperativeGeometricTeam, NonFinitePayloadGivesEveryVehicleItsHoverFailSafe) {
  Team team(0.05);
  CooperativeGeometricTeam law(team.plant, {.swing_feedback_m_s_rad = 0.5});
  law.update(team.vehicles, team.payload, team.ref, team.commands);
  const Eigen::Vector3d integral = law.swingIntegral_rad_s();
  team.payload.p_W.x() = NAN;
  law.update(team.vehicles, team.payload, team.ref, team.commands);
  for (const Command& c : team.commands) {
    EXPECT_TRUE(c.fail_safe);
    EXPECT_DOUBLE_EQ(c.thrust_N, (0.6 + 0.25 / 3) * 9.81);  // vehicle plus its share, hovering
    EXPECT_EQ(c.torque_B_Nm, Eigen::Vector3d::Zero());
  }
  EXPECT_EQ(law.swingIntegral_rad_s(), integral);  // state untouched
  Team bad_reference;
  bad_reference.ref.v_W.y() = INFINITY;
  law.update(bad_reference.vehicles, bad_reference.payload, bad_reference.ref,
             bad_reference.commands);
  for (const Command& c : bad_reference.commands) EXPECT_TRUE(c.fail_safe);
}

TEST(CooperativeGeometricTeam, OneNonFiniteVehicleFailsSafeAlone) {
  Team team;
  team.vehicles[1].w_B.z() = NAN;
  CooperativeGeometricTeam law(team.plant, {});
  law.update(team.vehicles, team.payload, team.ref, team.commands);
  EXPECT_FALSE(team.commands[0].fail_safe);
  EXPECT_TRUE(team.commands[1].fail_safe);
  EXPECT_FALSE(team.commands[2].fail_safe);
}

TEST(CooperativeGeometricTeam, WrongSizesAndBadGainsAreRejected) {
  Team team;
  CooperativeGeometricTeam law(team.plant, {});
  std::vector<Command> two(2);
  EXPECT_THROW(law.update(team.vehicles, team.payload, team.ref, two), std::invalid_argument);
  TeamPayloadState short_payload = team.payload;
  short_payload.line_taut.pop_back();
  try {
    law.update(team.vehicles, short_payload, team.ref, team.commands);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "cooperative-geometric: the payload state needs one entry per line (3) in "
              "line_dir_W, line_dir_rate_W, line_tension_N and line_taut, got 3, 3, 3, 2");
  }
  EXPECT_THROW(CooperativeGeometricTeam(team.plant, {.splay_angle_rad = M_PI / 2}),
               std::invalid_argument);
  EXPECT_THROW(CooperativeGeometricTeam(team.plant, {.kp_line_1_s2 = -1.0}), std::invalid_argument);
  TeamPlantModel short_list = team.plant;
  short_list.line_length_m.pop_back();
  EXPECT_THROW(CooperativeGeometricTeam(short_list, {}), std::invalid_argument);
}

TEST(CooperativeGeometricTeam, CloneCarriesTheSwingIntegralAndResetClearsIt) {
  Team team(0.05);
  CooperativeGeometricTeam law(team.plant, {.swing_feedback_m_s_rad = 0.5});
  for (int k = 0; k < 3; ++k) law.update(team.vehicles, team.payload, team.ref, team.commands);
  std::unique_ptr<TeamController> copy = law.clone();
  ASSERT_NE(copy, nullptr);
  std::vector<Command> from_copy(3);
  law.update(team.vehicles, team.payload, team.ref, team.commands);
  copy->update(team.vehicles, team.payload, team.ref, from_copy);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(team.commands[i].thrust_N, from_copy[i].thrust_N);
    EXPECT_EQ(team.commands[i].torque_B_Nm, from_copy[i].torque_B_Nm);
  }
  law.reset();
  EXPECT_EQ(law.swingIntegral_rad_s(), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace slungsim
