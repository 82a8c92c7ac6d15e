// The `payload:` section's kinds (rod, chain, cable): what each loads to, every rule with its
// position and key, and the shipped chain and cable worlds (columns, summary, the LQR's note).

#include <gtest/gtest.h>

#include "support/LoaderErrors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/Telemetry.hpp"
#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {
namespace {

using testing::errorOf;

using testing::contains;

TEST(PayloadSection, TheRodIsTheDefaultAndKeepsItsKeys) {
  const Scenario s =
      ScenarioLoader::loadString("payload: {mass_kg: 0.2, rod_length_m: 0.5}\n", "test.yaml");
  EXPECT_EQ(s.setup.payload.kind, PayloadKind::Rod);
  EXPECT_EQ(payloadLinkCount(s.setup.payload), 1);
  EXPECT_DOUBLE_EQ(payloadLength_m(s.setup.payload), 0.5);
  EXPECT_EQ(telemetryColumns(s.setup.payload).size(), telemetryColumns().size());
  EXPECT_EQ(telemetryColumns().size(), 47u);  // the columns every run had before links
}

TEST(PayloadSection, AChainCountSpreadsLengthAndLineMassEvenly) {
  const Scenario s = ScenarioLoader::loadString(
      "payload: {kind: chain, links: 4, length_m: 2.0, line_mass_kg: 0.04, mass_kg: 0.1}\n",
      "test.yaml");
  const PayloadParams& p = s.setup.payload;
  ASSERT_EQ(p.kind, PayloadKind::Chain);
  ASSERT_EQ(p.chain.size(), 4u);
  for (const ChainLink& l : p.chain) {
    EXPECT_DOUBLE_EQ(l.length_m, 0.5);
    EXPECT_DOUBLE_EQ(l.line_mass_kg, 0.01);
    EXPECT_DOUBLE_EQ(l.end_mass_kg, 0.0);
  }
  EXPECT_DOUBLE_EQ(payloadLength_m(p), 2.0);
  EXPECT_NEAR(payloadMass_kg(p), 0.14, 1e-15);
  EXPECT_FALSE(p.alpha_limit_enabled);  // the stop belongs to the rod
  const auto columns = telemetryColumns(p);
  ASSERT_EQ(columns.size(), 47u + 3 * 4);
  EXPECT_EQ(columns[47].name, "link1_x");
  EXPECT_EQ(columns.back().name, "link4_z");
}

TEST(PayloadSection, AChainListGivesEachLinkItsLengthAndMasses) {
  const Scenario s = ScenarioLoader::loadString(
      "payload:\n  kind: chain\n  mass_kg: 0.2\n  links:\n"
      "    - {length_m: 0.3, mass_kg: 0.1}\n    - {length_m: 0.7, line_mass_kg: 0.05}\n",
      "test.yaml");
  const PayloadParams& p = s.setup.payload;
  ASSERT_EQ(p.chain.size(), 2u);
  EXPECT_DOUBLE_EQ(p.chain[0].length_m, 0.3);
  EXPECT_DOUBLE_EQ(p.chain[0].end_mass_kg, 0.1);
  EXPECT_DOUBLE_EQ(p.chain[1].line_mass_kg, 0.05);
  EXPECT_DOUBLE_EQ(payloadLength_m(p), 1.0);
  EXPECT_NEAR(payloadMass_kg(p), 0.35, 1e-15);
}

TEST(PayloadSection, ACableReadsItsLengthElasticityAndSlackStart) {
  const Scenario s = ScenarioLoader::loadString(
      "payload: {kind: cable, length_m: 1.5, mass_kg: 0.1, elastic: {stiffness_EA_N: 500, "
      "damping_ratio: 0.1}}\ninitial: {load_distance_m: 1.2, position_m: [0, 0, 3]}\n",
      "test.yaml");
  const PayloadParams& p = s.setup.payload;
  EXPECT_EQ(p.kind, PayloadKind::Cable);
  EXPECT_DOUBLE_EQ(p.cable.length_m, 1.5);
  EXPECT_DOUBLE_EQ(p.cable.stiffness_EA_N, 500.0);
  EXPECT_DOUBLE_EQ(p.cable.damping_ratio, 0.1);
  EXPECT_DOUBLE_EQ(s.setup.vehicles[0].initial.load_distance_m, 1.2);
  const auto columns = telemetryColumns(p);
  ASSERT_EQ(columns.size(), 49u);
  EXPECT_EQ(columns[47].name, "tension");
  EXPECT_EQ(columns[48].name, "cable_distance");
}

TEST(PayloadSection, KeysOfAnotherKindAreErrorsAtTheirLine) {
  const std::string rod_key = errorOf("name: t\npayload:\n  kind: cable\n  rod_length_m: 1.0\n");
  EXPECT_TRUE(contains(rod_key, "test.yaml:4")) << rod_key;
  EXPECT_TRUE(contains(rod_key, "payload.rod_length_m")) << rod_key;
  EXPECT_TRUE(contains(rod_key, "its length is length_m")) << rod_key;
  const std::string stop = errorOf(
      "payload:\n  kind: chain\n  links: 3\n  line_mass_kg: 0.1\n"
      "  alpha_limit: {enabled: true}\n");
  EXPECT_TRUE(contains(stop, "payload.alpha_limit")) << stop;
  const std::string links = errorOf("payload: {kind: rod, links: 3}\n");
  EXPECT_TRUE(contains(links, "payload.links")) << links;
  EXPECT_TRUE(contains(links, "kind chain")) << links;
  const std::string elastic = errorOf(
      "payload: {kind: chain, links: 2, line_mass_kg: 0.1, "
      "elastic: {stiffness_EA_N: 10}}\n");
  EXPECT_TRUE(contains(elastic, "payload.elastic")) << elastic;
  const std::string kind = errorOf("payload: {kind: rope}\n");
  EXPECT_TRUE(contains(kind, "payload.kind")) << kind;
  EXPECT_TRUE(contains(kind, "chain")) << kind;
}

TEST(PayloadSection, SwitchingTheKindWithSetDropsTheFilesKeysOfTheOldKind) {
  const std::string rod_world =
      "payload: {mass_kg: 0.1, rod_length_m: 0.2, alpha_limit: "
      "{enabled: true}}\n";
  const Scenario cable = ScenarioLoader::loadString(rod_world, "test.yaml",
                                                    {"payload.kind=cable", "payload.length_m=0.7"});
  EXPECT_EQ(cable.setup.payload.kind, PayloadKind::Cable);
  EXPECT_DOUBLE_EQ(cable.setup.payload.cable.length_m, 0.7);
  // A key of the old kind given with --set still must fit the new one.
  const std::string bad = errorOf(rod_world, {"payload.kind=cable", "payload.rod_length_m=1"});
  EXPECT_TRUE(contains(bad, "--set payload.rod_length_m=1")) << bad;
  // Without the switch the file's own mix of kinds is an error at its line.
  const std::string mixed = errorOf("payload: {kind: cable, rod_length_m: 0.2}\n");
  EXPECT_TRUE(contains(mixed, "test.yaml:1")) << mixed;
}

TEST(PayloadSection, BadChainsAndCablesNameTheirKeyAndRule) {
  // A multi-link chain without any mass in its links cannot be a Featherstone chain.
  EXPECT_TRUE(
      contains(errorOf("payload: {kind: chain, links: 3, length_m: 1}\n"), "payload.links"));
  EXPECT_TRUE(contains(errorOf("payload: {kind: chain, links: 0}\n"), "payload.links"));
  EXPECT_TRUE(
      contains(errorOf("payload: {kind: chain, links: 201, line_mass_kg: 1}\n"), "payload.links"));
  const std::string massless =
      errorOf("payload:\n  kind: chain\n  links:\n    - {length_m: 0.3}\n    - {length_m: 0.3}\n");
  EXPECT_TRUE(contains(massless, "test.yaml:4")) << massless;
  EXPECT_TRUE(contains(massless, "payload.links.0.mass_kg")) << massless;
  EXPECT_TRUE(contains(errorOf("payload: {kind: cable, length_m: -1}\n"), "payload.length_m"));
  const std::string damping = errorOf("payload: {kind: cable, elastic: {damping_ratio: 0.1}}\n");
  EXPECT_TRUE(contains(damping, "payload.elastic.damping_ratio")) << damping;
  // Too stiff for the step: omega dt = sqrt(1e7 / 1 / 0.0857) * 1e-3 = 10.8.
  const std::string stiff = errorOf(
      "payload: {kind: cable, length_m: 1, mass_kg: 0.1, elastic: {stiffness_EA_N: 1e7}}\n");
  EXPECT_TRUE(contains(stiff, "payload.elastic.stiffness_EA_N")) << stiff;
  EXPECT_TRUE(contains(stiff, "omega dt")) << stiff;
  const std::string far =
      errorOf("payload: {kind: cable, length_m: 1}\ninitial: {load_distance_m: 1.5}\n");
  EXPECT_TRUE(contains(far, "initial.load_distance_m")) << far;
  const std::string close =
      errorOf("payload: {kind: cable, length_m: 1}\ninitial: {load_distance_m: 0.0001}\n");
  EXPECT_TRUE(contains(close, "test.yaml:2")) << close;
  EXPECT_TRUE(contains(close, "initial.load_distance_m")) << close;
  const std::string not_cable = errorOf("initial: {load_distance_m: 0.1}\n");
  EXPECT_TRUE(contains(not_cable, "kind cable")) << not_cable;
}

TEST(PayloadSection, AChainOrCableMayStartDeflectedInBothPlanes) {
  // The rod without its beta hinge must start with beta = 0; a chain or cable swings freely.
  EXPECT_TRUE(contains(errorOf("initial: {beta_rad: 0.1}\n"), "initial.beta_rad"));
  const Scenario s = ScenarioLoader::loadString(
      "payload: {kind: chain, links: 2, line_mass_kg: 0.02}\ninitial: {beta_rad: 0.1}\n",
      "test.yaml");
  auto sim = buildSimulation(s);
  const Observation o = sim->trueObservation();
  EXPECT_NEAR(o.beta_rad, 0.1, 1e-12);
  EXPECT_NEAR(o.alpha_rad, s.setup.vehicles[0].initial.alpha_rad, 1e-12);
  // Both links start along the same direction, the load at the chain's length.
  ASSERT_EQ(o.payload.link_dir_W.size(), 2u);
  EXPECT_LT((o.payload.link_dir_W[0] - o.payload.link_dir_W[1]).norm(), 1e-12);
  const Eigen::Vector3d attachment = o.p_W;  // hinge offset 0
  EXPECT_NEAR((o.payload.load_p_W - attachment).norm(), payloadLength_m(s.setup.payload), 1e-12);
}

TEST(PayloadSection, TheShippedRopeAndCableWorldsRunAndSayWhatTheyAre) {
  for (const std::string name :
       {"long-cable-abrupt-stop", "long-cable-abrupt-stop-no-feedback", "slack-cable-liftoff"}) {
    const Scenario s =
        ScenarioLoader::loadFile(ScenarioLoader::worldsDirectory() + "/" + name + ".yaml");
    EXPECT_NE(s.setup.payload.kind, PayloadKind::Rod) << name;
  }
  const Scenario rope =
      ScenarioLoader::loadFile(ScenarioLoader::worldsDirectory() + "/long-cable-abrupt-stop.yaml");
  EXPECT_EQ(payloadLinkCount(rope.setup.payload), 6);
  EXPECT_NEAR(payloadLength_m(rope.setup.payload), 3.0, 1e-12);
  Scenario lqr =
      ScenarioLoader::loadFile(ScenarioLoader::worldsDirectory() + "/long-cable-abrupt-stop.yaml",
                               {"controller.name=lqr", "duration_s=2"});
  const RunOutput out = runScenario(lqr, {});
  EXPECT_TRUE(contains(out.controller_note, "rigid-rod")) << out.controller_note;
  const std::string summary = summaryJson(lqr, out, {});
  EXPECT_TRUE(contains(summary, "\"kind\": \"chain\"")) << summary;
  EXPECT_TRUE(contains(summary, "\"controller_note\"")) << summary;
}

TEST(PayloadSection, TheLiftOffSnatchesTheLoadOnceAndHangsItAtItsWeight) {
  const Scenario s =
      ScenarioLoader::loadFile(ScenarioLoader::worldsDirectory() + "/slack-cable-liftoff.yaml");
  RunOptions options;
  options.keep_samples = true;
  const RunOutput out = runScenario(s, options);
  ASSERT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  EXPECT_EQ(out.result.line_snatch_count, 1);
  // Slack at the start: the vehicle rises 1.5 - 0.95 = 0.55 m before the line comes taut.
  EXPECT_GT(out.result.first_taut_time_s, 0.1);
  EXPECT_LT(out.result.first_taut_time_s, 3.0);
  // The snatch is a one-step impulse, far above the load's weight; at the end it hangs still.
  const double weight_N = s.setup.payload.mass_kg * s.setup.sim.gravity_m_s2;
  EXPECT_GT(out.result.max_line_tension_N, 10 * weight_N);
  const SimSample& last = out.telemetry.samples().back();
  EXPECT_NEAR(last.vehicles.front().line_tension_N, weight_N, 0.01 * weight_N);
  for (const SimSample& sample : out.telemetry.samples())
    EXPECT_GE(sample.vehicles.front().line_tension_N, 0.0);
}

// README (Validation, "The rod worlds are pinned"): the long rope's abrupt stop with and without
// alpha feedback. Each world is 40 s of a six-link chain at 1 kHz.
struct RopeSwing {
  double peak_at_stop_rad = 0.0;  ///< the stop metric's peak |alpha|
  double max_20_30_rad = 0.0;     ///< largest |alpha| with t in [20, 30) s
  double max_30_40_rad = 0.0;     ///< ... in [30, 40] s
};

RopeSwing ropeSwing(const std::string& world) {
  const Scenario s = ScenarioLoader::loadFile(ScenarioLoader::worldsDirectory() + "/" + world);
  RunOptions options;
  options.keep_samples = true;
  const RunOutput out = runScenario(s, options);
  EXPECT_EQ(out.result.status, RunStatus::Completed) << out.result.message;
  RopeSwing swing;
  EXPECT_EQ(out.metrics.stops.size(), 1u) << world;
  if (!out.metrics.stops.empty()) swing.peak_at_stop_rad = out.metrics.stops.front().peak_alpha_rad;
  for (const SimSample& x : out.telemetry.samples()) {
    const double a = std::abs(x.vehicles.front().alpha_rad);
    if (x.t_s >= 20.0 && x.t_s < 30.0) swing.max_20_30_rad = std::max(swing.max_20_30_rad, a);
    if (x.t_s >= 30.0) swing.max_30_40_rad = std::max(swing.max_30_40_rad, a);
  }
  std::printf("%s: peak at the stop %.4f rad, max |alpha| 20-30 s %.4f rad, 30-40 s %.4f rad\n",
              world.c_str(), swing.peak_at_stop_rad, swing.max_20_30_rad, swing.max_30_40_rad);
  return swing;
}

TEST(PayloadSection, TheLongRopeSwingsLessAndDiesOutWithAlphaFeedback) {
  // GIVEN the 3 m rope's abrupt stop (the reference drops from 8 m/s to 0 at t = 15 s) with the
  //       sliding-mode law's alpha feedback and without it (k_alpha = 0, all else equal)
  // WHEN both 40 s worlds run (~2 s each)
  const RopeSwing with = ropeSwing("long-cable-abrupt-stop.yaml");
  const RopeSwing without = ropeSwing("long-cable-abrupt-stop-no-feedback.yaml");
  // THEN the numbers the README quotes hold. The runs are deterministic; the tolerance is the
  // README's rounding, half a unit in its last digit, plus as much again for a compiler that
  // rounds differently (scripts/sanitize.sh's clang build). Measured
  // 0.9935 / 1.2126 rad at the stop, 0.2441 / 0.7145 rad in 20-30 s, 0.0093 / 0.2354 rad in
  // 30-40 s.
  EXPECT_NEAR(with.peak_at_stop_rad, 0.99, 0.01);
  EXPECT_NEAR(without.peak_at_stop_rad, 1.21, 0.01);
  EXPECT_NEAR(with.max_20_30_rad, 0.24, 0.01);
  EXPECT_NEAR(without.max_20_30_rad, 0.71, 0.01);
  EXPECT_NEAR(with.max_30_40_rad, 0.009, 0.001);
  EXPECT_NEAR(without.max_30_40_rad, 0.235, 0.001);
  // AND what they mean: the feedback lowers the peak, and the swing it leaves in 30-40 s is
  //     more than 20x smaller
  EXPECT_LT(with.peak_at_stop_rad, without.peak_at_stop_rad);
  EXPECT_LT(with.max_20_30_rad, without.max_20_30_rad);
  EXPECT_LT(20 * with.max_30_40_rad, without.max_30_40_rad);
}

}  // namespace
}  // namespace slungsim
