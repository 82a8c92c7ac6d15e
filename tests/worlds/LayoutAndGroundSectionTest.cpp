// The rotor layout (`vehicle.rotors.layout` / `arms`) and `ground` sections: what they load to,
// every rule with its position, and the x-frame hover world.

#include <gtest/gtest.h>

#include "support/LoaderErrors.hpp"

#include <cmath>

#include "engine/Mixer.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"
#include "worlds/SceneSummary.hpp"

namespace slungsim {
namespace {

using testing::errorOf;

using testing::contains;

TEST(RotorLayoutSection, PlusIsTheDefaultAndXIsTheTurnedLayout) {
  const Scenario plus = ScenarioLoader::loadString("name: t\n", "test.yaml");
  EXPECT_TRUE(Mixer(plus.setup.vehicles[0].params.rotors).isPlusLayout());
  const Scenario x = ScenarioLoader::loadString("vehicle: {rotors: {layout: x}}\n", "test.yaml");
  const auto g = rotorGeometry(x.setup.vehicles[0].params.rotors);
  const double a = 0.16 / std::sqrt(2.0);
  EXPECT_LT((g[0].position_B_m - Eigen::Vector3d(-a, a, 0)).norm(), 1e-15);  // rear left
  EXPECT_LT((g[3].position_B_m - Eigen::Vector3d(a, a, 0)).norm(), 1e-15);   // front left
  EXPECT_EQ(g[0].spin, -1);
  EXPECT_EQ(g[3].spin, +1);
}

TEST(RotorLayoutSection, AnExplicitArmListGivesAnglesSpinsLengthsAndAxes) {
  const Scenario sc = ScenarioLoader::loadString(
      "vehicle:\n  rotors:\n    arms:\n"
      "      - {angle_deg: 90, spin: cw}\n"
      "      - {angle_deg: -90, spin: cw, length_m: 0.2}\n"
      "      - {angle_rad: 3.141592653589793, spin: ccw}\n"
      "      - {angle_deg: 0, spin: ccw, thrust_axis: [0, 0, 2]}\n",
      "test.yaml");
  const auto g = rotorGeometry(sc.setup.vehicles[0].params.rotors);
  EXPECT_EQ(g[0].position_B_m, Eigen::Vector3d(0, 0.16, 0));
  EXPECT_EQ(g[1].position_B_m, Eigen::Vector3d(0, -0.2, 0));
  EXPECT_EQ(g[2].position_B_m, Eigen::Vector3d(-0.16, 0, 0));
  EXPECT_EQ(g[3].thrust_axis_B, Eigen::Vector3d::UnitZ());  // normalised
  EXPECT_EQ(g[2].spin, +1);
}

TEST(RotorLayoutSection, BadLayoutsNameTheirPositionKeyAndRule) {
  EXPECT_EQ(
      errorOf("vehicle: {rotors: {layout: h}}\n"),
      "test.yaml:1:28: key 'vehicle.rotors.layout': expected one of plus, x, got \"h\"; did you "
      "mean 'x'?");
  const std::string arm = "{angle_deg: 0, spin: cw}";
  EXPECT_TRUE(contains(errorOf("vehicle: {rotors: {layout: x, arms: [" + arm + "]}}\n"),
                       "key 'vehicle.rotors.arms': give either layout or arms, not both"));
  const std::string three =
      errorOf("vehicle: {rotors: {arms: [" + arm + ", " + arm + ", " + arm + "]}}\n");
  EXPECT_TRUE(contains(three,
                       "test.yaml:1:26: key 'vehicle.rotors.arms': expected a list of 4 "
                       "rotors (the vehicle has four), got 3"))
      << three;
  const std::string four_same = "[" + arm + ", " + arm + ", " + arm + ", " + arm + "]";
  EXPECT_TRUE(contains(errorOf("vehicle: {rotors: {arms: " + four_same + "}}\n"),
                       "key 'vehicle.rotors.arms': the rotor layout (RotorParams::arms) cannot "
                       "produce thrust, roll, pitch and yaw independently"));
  const std::string no_spin =
      errorOf("vehicle:\n  rotors:\n    arms:\n      - {angle_deg: 0}\n      - " + arm +
              "\n      - " + arm + "\n      - " + arm + "\n");
  EXPECT_TRUE(contains(no_spin, "test.yaml:4:9: key 'vehicle.rotors.arms.0': expected key 'spin'"))
      << no_spin;
  const std::string both =
      errorOf("vehicle: {rotors: {arms: [{angle_deg: 0, angle_rad: 0, spin: cw}, " + arm + ", " +
              arm + ", " + arm + "]}}\n");
  EXPECT_TRUE(contains(both,
                       "key 'vehicle.rotors.arms.0.angle_rad': expected exactly one of "
                       "angle_deg and angle_rad"))
      << both;
  EXPECT_TRUE(contains(errorOf("vehicle: {rotors: {arms: [{angle_deg: 0, spin: left}, " + arm +
                               ", " + arm + ", " + arm + "]}}\n"),
                       "key 'vehicle.rotors.arms.0.spin': expected one of cw, ccw, got \"left\""));
  EXPECT_TRUE(contains(errorOf("vehicle: {rotors: {arms: [{angle_deg: 0, spin: cw, thrust_axis: "
                               "[0, 1, 0]}, " +
                               arm + ", " + arm + ", " + arm + "]}}\n"),
                       "key 'vehicle.rotors.arms.0.thrust_axis': expected a nonzero vector with a "
                       "positive z component"));
}

TEST(GroundSection, OffByDefaultAndReadWhenGiven) {
  EXPECT_FALSE(ScenarioLoader::loadString("name: t\n", "test.yaml").setup.sim.ground.enabled);
  const Scenario sc = ScenarioLoader::loadString(
      "ground: {enabled: true, height_m: -1, friction: 0.5, restitution: 0.3}\n"
      "limits: {max_touchdown_speed_m_s: 1.5}\n",
      "test.yaml");
  EXPECT_TRUE(sc.setup.sim.ground.enabled);
  EXPECT_EQ(sc.setup.sim.ground.height_m, -1.0);
  EXPECT_EQ(sc.setup.sim.ground.friction, 0.5);
  EXPECT_EQ(sc.setup.sim.ground.restitution, 0.3);
  EXPECT_EQ(sc.setup.sim.limits.max_touchdown_speed_m_s, 1.5);
}

TEST(GroundSection, TheLoadsTouchdownLimitDefaultsToTwoAndIsRead) {
  // GIVEN nothing, THEN 2 m/s (a 0.2 m drop, as the vehicle's); GIVEN a value or .inf, THEN it
  EXPECT_EQ(ScenarioLoader::loadString("name: t\n", "test.yaml")
                .setup.sim.limits.max_load_touchdown_speed_m_s,
            2.0);
  const Scenario sc = ScenarioLoader::loadString(
      "limits: {max_touchdown_speed_m_s: 1.5, max_load_touchdown_speed_m_s: 3.25}\n", "test.yaml");
  EXPECT_EQ(sc.setup.sim.limits.max_load_touchdown_speed_m_s, 3.25);
  EXPECT_EQ(sc.setup.sim.limits.max_touchdown_speed_m_s, 1.5);
  EXPECT_TRUE(std::isinf(
      ScenarioLoader::loadString("limits:\n  max_load_touchdown_speed_m_s: .inf\n", "test.yaml")
          .setup.sim.limits.max_load_touchdown_speed_m_s));
  // a bad value is an error at its own line and column
  EXPECT_EQ(errorOf("ground: {enabled: false}\nlimits:\n  max_load_touchdown_speed_m_s: -0.5\n"),
            "test.yaml:3:33: key 'limits.max_load_touchdown_speed_m_s': expected a number in [0, "
            "1e+06] or .inf, got \"-0.5\"");
  EXPECT_EQ(errorOf("limits: {max_load_touchdown_speed_m_s: fast}\n"),
            "test.yaml:1:40: key 'limits.max_load_touchdown_speed_m_s': expected a number in [0, "
            "1e+06] or .inf, got \"fast\"");
}

TEST(GroundSection, BadValuesAndAStartBelowTheGroundArePositionedErrors) {
  EXPECT_EQ(errorOf("ground: {restitution: 1.5}\n"),
            "test.yaml:1:23: key 'ground.restitution': expected a number in [0, 1], got \"1.5\"");
  EXPECT_EQ(errorOf("limits: {max_touchdown_speed_m_s: -1}\n"),
            "test.yaml:1:35: key 'limits.max_touchdown_speed_m_s': expected a number in [0, "
            "1e+06] or .inf, got \"-1\"");
  // the paper's start (z = 0, the mass 0.2 m below) with a ground at 0: both start underground
  const std::string paper = errorOf("ground: {enabled: true, height_m: 0}\n");
  EXPECT_TRUE(contains(paper,
                       "test.yaml:1:35: key 'ground.height_m': expected the vehicle's "
                       "contact sphere to start on or above ground.height_m = 0 m (it may "
                       "rest on it), got its bottom at z = -0.05 m"))
      << paper;
  const std::string load = errorOf(
      "ground: {enabled: true}\ninitial: {position_m: [0, 0, 0.1], alpha_rad: 0, "
      "pitch_rad: 0}\n");
  EXPECT_TRUE(contains(load,
                       "test.yaml:2:23: key 'initial.position_m': expected the load's "
                       "contact sphere to start on or above ground.height_m = 0 m (it may "
                       "rest on it), got its bottom at z = -0.11 m"))
      << load;
  const std::string vehicle = errorOf(
      "ground: {enabled: true}\ninitial: {position_m: [0, 0, 0.02], alpha_rad: 1.4, "
      "pitch_rad: 0}\npayload: {alpha_limit: {enabled: false}}\n");
  EXPECT_TRUE(contains(vehicle,
                       "test.yaml:2:23: key 'initial.position_m': expected the "
                       "vehicle's contact sphere to start on or above"))
      << vehicle;
  // resting exactly on it is allowed: the bob sphere (1 cm) at the plane
  EXPECT_EQ(errorOf("ground: {enabled: true}\ninitial: {position_m: [0, 0, 0.21], alpha_rad: 0, "
                    "pitch_rad: 0}\n"),
            "no error");
}

TEST(XFrameHover, ReachesTheSetpointOnTheXFrame) {
  // GIVEN Fig. 2's hover on the x frame, WHEN it runs 20 s
  const Scenario sc = ScenarioLoader::loadFile(ScenarioLoader::resolve("x-frame-hover"));
  ASSERT_FALSE(Mixer(sc.setup.vehicles[0].params.rotors).isPlusLayout());
  const RunOutput out = runScenario(sc);
  ASSERT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  // THEN it holds (2, 0, 5) within 1 cm, level and with the swing gone (1 mrad)
  const SimSample& end = out.telemetry.samples().back();
  EXPECT_LT((end.body.vehicles.front().p_W - Eigen::Vector3d(2, 0, 5)).norm(), 0.01);
  EXPECT_LT(std::abs(end.vehicles.front().pitch_rad), 1e-3);
  EXPECT_LT(std::abs(end.vehicles.front().alpha_rad), 1e-3);
  // and its rotors share the pitch work: during the first pitch-up all four forces differ
  // pairwise from the "+" pattern (f1 = f2 when only pitching on a "+" frame)
  bool diagonal_split = false;
  for (const SimSample& s : out.telemetry.samples()) {
    if (s.t_s > 1.0) break;
    if (std::abs(s.vehicles.front().rotor_thrust_N[0] - s.vehicles.front().rotor_thrust_N[1]) > 0.1)
      diagonal_split = true;
  }
  EXPECT_TRUE(diagonal_split);
}

TEST(RotorLayoutSection, TheSummarysSceneCarriesTheLayoutForReplay) {
  // render --from draws the rotors where the physics put them: the x layout's hubs at 45 deg
  const Scenario x = ScenarioLoader::loadString("vehicle:\n  rotors: {layout: x}\n", "x.yaml");
  const auto scene = sceneSummary(x);
  const double h = 0.16 / std::sqrt(2.0);
  const auto& hubs = scene.at("rotor_positions_B_m");
  ASSERT_EQ(hubs.size(), 4u);
  EXPECT_NEAR(hubs[3][0].get<double>(), h, 1e-15);  // rotor 4: front left
  EXPECT_NEAR(hubs[3][1].get<double>(), h, 1e-15);
  EXPECT_NEAR(hubs[0][0].get<double>(), -h, 1e-15);  // rotor 1: rear left
  EXPECT_NEAR(hubs[0][1].get<double>(), h, 1e-15);
  EXPECT_EQ(scene.at("rotor_spin_directions"), nlohmann::ordered_json::parse("[-1, -1, 1, 1]"));
}

}  // namespace
}  // namespace slungsim
