// Numeric keys: integer ranges, non-finite and huge values at every key the loader reads, the
// bounded run length and the gains' domains.

#include "worlds/ScenarioLoader.hpp"
#include "worlds/ScenarioSchema.hpp"

#include <gtest/gtest.h>

#include "support/LoaderErrors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "worlds/YamlSection.hpp"

namespace slungsim {
namespace {

using testing::errorOf;

// Issue 12, item 3: integers are integers; the seed takes the full unsigned 64-bit range.
TEST(ScenarioLoader, IntegerKeysHaveTheirRealRange) {
  auto seed = [](const std::string& v) {
    return ScenarioLoader::loadString("seed: " + v + "\n", "t").setup.sim.seed;
  };
  EXPECT_EQ(seed("1"), 1u);  // today's seeds keep their value (and so their streams)
  EXPECT_EQ(seed("2147483647"), 2147483647u);
  EXPECT_EQ(seed("2147483648"), 2147483648u);  // used to collapse with the next two
  EXPECT_EQ(seed("3000000000"), 3000000000u);
  EXPECT_EQ(seed("18446744073709551615"), 18446744073709551615u);
  for (const char* bad : {"1e19", ".inf", "1.5", "-1", "18446744073709551616"}) {
    EXPECT_EQ(errorOf(std::string("seed: ") + bad + "\n"),
              std::string("test.yaml:1:7: key 'seed': expected a whole number in [0, "
                          "18446744073709551615], got \"") +
                  bad + "\"");
  }
  EXPECT_EQ(errorOf("name: t\n", {"sensors.latency_control_periods=2147483647"}),
            "--set sensors.latency_control_periods=2147483647: key "
            "'sensors.latency_control_periods': expected a whole number in [0, 1000], got "
            "\"2147483647\"");
  EXPECT_EQ(errorOf("sensors:\n  latency_control_periods: 1e12\n"),
            "test.yaml:2:28: key 'sensors.latency_control_periods': expected a whole number in "
            "[0, 1000], got \"1e12\"");
  EXPECT_EQ(errorOf("name: t\n", {"reference.cycles=2147483647"}),
            "--set reference.cycles=2147483647: key 'reference.cycles': expected a whole number in "
            "[1, 1000000], got \"2147483647\"");
}

// Item 4 / issue 17 item 10: .inf, NaN and absurd magnitudes are rejected at the key, for every
// numeric key. The keys are not a hand-kept list: they are what the loader itself reads
// (NumberKeyRecorder, worlds/YamlSection.hpp) while loading every shipped world and the inputs
// below, which between them take every branch that reads a number: each payload kind (a chain as
// a count and as a list), rotor arms by degrees and by radians, every wind part (two gusts, by
// duration and by length), drag, ground, limits, sensors, noise, a gain and waypoints.
const std::vector<std::string>& branchInputs() {
  static const std::vector<std::string> inputs = {
      // rod with beta, its stop and friction; arms in degrees; every section that has numbers
      "vehicle:\n"
      "  collision_radius_m: 0.2\n"
      "  rotors:\n"
      "    arms:\n"
      "      - {angle_deg: 0, spin: ccw, length_m: 0.16, thrust_axis: [0, 0, 1]}\n"
      "      - {angle_deg: 90, spin: cw, length_m: 0.16}\n"
      "      - {angle_deg: 180, spin: ccw, length_m: 0.16}\n"
      "      - {angle_deg: 270, spin: cw, length_m: 0.16}\n"
      "payload:\n"
      "  beta_enabled: true\n"
      "  bearing_friction_Nm_s: 0.001\n"
      "  alpha_limit: {enabled: true, angle_rad: 0.7}\n"
      "initial: {alpha_rad: 0.1, beta_rad: 0.05, beta_rate_rad_s: 0.1}\n"
      "controller: {name: sliding-mode, gains: {k_alpha_m_s_rad: 0.5}}\n"
      "reference: {kind: sawtooth-velocity, cycles: 2}\n"
      "sensors: {latency_control_periods: 1, jitter_max_ticks: 1}\n"
      "ground: {enabled: true, height_m: -10, friction: 0.5, restitution: 0.2}\n"
      "limits: {max_touchdown_speed_m_s: 5}\n"
      "wind:\n"
      "  mean: {speed_m_s: 2, from_azimuth_deg: 90}\n"
      "  gusts:\n"
      "    - {onset_s: 1, duration_s: 2, amplitude_m_s: [1, 0, 0]}\n"
      "    - {shape: return_to_zero, onset_s: 3, length_m: 10, reference_airspeed_m_s: 5}\n"
      "  turbulence: {wind20ft_m_s: 3, altitude_m: 10}\n"
      "  shear: {kind: logarithmic, reference_height_m: 10, roughness_length_m: 0.1}\n"
      "drag: {mass_cd: 0.5}\n",
      // arms in radians; the mean wind as a vector; turbulence by sigma
      "vehicle:\n"
      "  rotors:\n"
      "    arms:\n"
      "      - {angle_rad: 0, spin: ccw, length_m: 0.16}\n"
      "      - {angle_rad: 1.5707963, spin: cw, length_m: 0.16}\n"
      "      - {angle_rad: 3.1415927, spin: ccw, length_m: 0.16}\n"
      "      - {angle_rad: 4.712389, spin: cw, length_m: 0.16}\n"
      "wind:\n"
      "  mean: {velocity_m_s: [1, 0, 0]}\n"
      "  turbulence: {sigma_m_s: [1, 1, 1], scale_length_m: [10, 10, 10]}\n",
      // a chain as a count
      "payload: {kind: chain, links: 3, length_m: 1, line_mass_kg: 0.03, link_mass_kg: 0.01,\n"
      "          bearing_friction_Nm_s: 0.001}\n",
      // a chain as a list
      "payload:\n"
      "  kind: chain\n"
      "  links:\n"
      "    - {length_m: 0.5, mass_kg: 0.01, line_mass_kg: 0.01}\n"
      "    - {length_m: 0.5, line_mass_kg: 0.01}\n",
      // rotor faults
      "vehicle:\n  faults:\n    - {rotor: 2, at_s: 1, thrust_fraction: 0.5}\n",
      // an elastic cable starting slack
      "payload: {kind: cable, length_m: 1, elastic: {stiffness_EA_N: 100, damping_ratio: 0.1}}\n"
      "initial: {load_distance_m: 0.5}\n",
      // waypoints, one with its own yaw
      "reference:\n"
      "  kind: waypoints\n"
      "  waypoints:\n"
      "    - {t_s: 1, position_m: [0, 0, 5], yaw_rad: 0.5}\n"
      "    - {t_s: 3, position_m: [1, 0, 5]}\n",
  };
  return inputs;
}

struct RecordedKey {
  NumberKeyRecorder::Key key;
  std::string yaml;  ///< an input in which the loader reads it
};

/// Every numeric key the loader reads, each with the first input that reads it.
std::vector<RecordedKey> numericKeysTheLoaderReads() {
  std::vector<std::string> inputs = branchInputs();
  for (const std::string& path : ScenarioLoader::shippedWorlds()) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    inputs.push_back(text.str());
  }
  std::vector<RecordedKey> out;
  std::set<std::string> seen;
  for (const std::string& yaml : inputs) {
    NumberKeyRecorder recorder;
    EXPECT_NO_THROW(ScenarioLoader::loadString(yaml, "test.yaml")) << yaml;
    for (const NumberKeyRecorder::Key& key : recorder.keys()) {
      if (seen.insert(key.path).second) out.push_back({key, yaml});
    }
  }
  return out;
}

/// Every numeric key of the schema (worlds/ScenarioSchema.hpp) but the gains, a list's elements
/// written "[]" ("wind.gusts[].onset_s").
std::set<std::string> numericSchemaKeys() {
  std::set<std::string> paths;
  for (const KeyInfo& info : scenarioSchema()) {
    const bool numeric = info.type == KeyType::Number || info.type == KeyType::Integer ||
                         info.type == KeyType::Unsigned || info.type == KeyType::Vector3;
    if (numeric && info.path.find(".gains.") == std::string::npos) paths.insert(info.path);
  }
  return paths;
}

/// "wind.gusts.0.onset_s" -> "wind.gusts[].onset_s".
std::string schemaPath(const std::string& recorded) {
  return std::regex_replace(recorded, std::regex(R"(\.[0-9]+(\.|$))"), "[]$1");
}

TEST(ScenarioLoader, EveryNumberKeyRejectsNonFiniteAndHugeValues) {
  const std::vector<RecordedKey> keys = numericKeysTheLoaderReads();
  // The inputs reach every read site: each numeric key of the schema is among the recorded keys
  // (a key added in a branch no input takes fails here, naming it).
  std::set<std::string> recorded;
  for (const RecordedKey& k : keys) recorded.insert(schemaPath(k.key.path));
  const std::set<std::string> schema = numericSchemaKeys();
  EXPECT_GT(schema.size(), 90u);  // the schema lists the keys
  for (const std::string& path : schema) {
    EXPECT_TRUE(recorded.contains(path)) << "no input makes the loader read '" << path << "'";
  }
  // The keys where .inf means something ("never"): a constant-velocity reference that never
  // stops, a ground that never crashes the vehicle or the load. Every other key rejects it.
  const std::set<std::string> infinity_allowed = {"reference.duration_s",
                                                  "limits.max_touchdown_speed_m_s",
                                                  "limits.max_load_touchdown_speed_m_s"};
  int checked = 0;
  for (const RecordedKey& k : keys) {
    const std::string& key = k.key.path;
    std::vector<std::string> values = {"[1, .inf, 1]", "[.nan, 0, 1]", "[0, 1, 1e308]"};
    if (k.key.kind != NumberKeyRecorder::Kind::Vector) values = {".inf", "-.inf", ".nan", "1e308"};
    for (const std::string& v : values) {
      if (v == ".inf" && infinity_allowed.contains(key)) continue;
      const std::string e = errorOf(k.yaml, {key + "=" + v});
      EXPECT_EQ(e.rfind("--set " + key + "=" + v + ": key '" + key + "': expected ", 0), 0u) << e;
      if (k.key.kind != NumberKeyRecorder::Kind::Vector) {
        EXPECT_NE(e.find("got \"" + v + "\""), std::string::npos) << e;
      }
      ++checked;
    }
  }
  for (const std::string& key : infinity_allowed) {
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](const RecordedKey& k) {
      return k.key.path == key;
    })) << key;
  }
  std::printf("%zu numeric keys read by the loader (%zu keys in the schema), %d values rejected\n",
              keys.size(), schema.size(), checked);
  // ... and the previously missed parts are among them
  for (const std::string key : {"payload.links", "payload.length_m", "payload.links.0.line_mass_kg",
                                "payload.elastic.stiffness_EA_N", "initial.load_distance_m",
                                "ground.height_m", "limits.max_touchdown_speed_m_s",
                                "wind.gusts.1.length_m", "vehicle.rotors.arms.0.angle_deg",
                                "controller.gains.k_alpha_m_s_rad", "seed", "reference.cycles"}) {
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](const RecordedKey& k) {
      return k.key.path == key;
    })) << key;
  }
  // The .inf that means "never" loads as +inf.
  EXPECT_EQ(ScenarioLoader::loadString("reference: {duration_s: .inf}\n", "t").reference.duration_s,
            INFINITY);
  EXPECT_EQ(ScenarioLoader::loadString("limits: {max_touchdown_speed_m_s: .inf}\n", "t")
                .setup.sim.limits.max_touchdown_speed_m_s,
            INFINITY);
  EXPECT_EQ(ScenarioLoader::loadString("limits: {max_load_touchdown_speed_m_s: .inf}\n", "t")
                .setup.sim.limits.max_load_touchdown_speed_m_s,
            INFINITY);
}

TEST(ScenarioLoader, RunLengthIsBounded) {
  EXPECT_EQ(errorOf("name: t\n", {"duration_s=1e9"}),
            "--set duration_s=1e9: key 'duration_s': expected a number in (0, 1e+07], got \"1e9\"");
  EXPECT_EQ(errorOf("name: t\n", {"rates.physics_hz=1e9"}),
            "--set rates.physics_hz=1e9: key 'rates.physics_hz': expected a number in (0, 1e+06], "
            "got \"1e9\"");
  EXPECT_EQ(errorOf("duration_s: 1e7\n"),
            "test.yaml:1:13: key 'duration_s': expected duration_s x rates.physics_hz <= 1e+09 "
            "physics ticks, got 1e+07 s x 1000 Hz = 1e+10 ticks");
  EXPECT_EQ(ScenarioLoader::loadString("rates: {physics_hz: 1000000}\n", "t").setup.sim.duration_s,
            20.0);  // 2e7 ticks: fine
  EXPECT_EQ(errorOf("duration_s: 2000\nrates: {physics_hz: 1000000}\n"),
            "test.yaml:1:13: key 'duration_s': expected duration_s x rates.physics_hz <= 1e+09 "
            "physics ticks, got 2000 s x 1e+06 Hz = 2e+09 ticks");
  EXPECT_EQ(errorOf("rates: {physics_hz: 333.33, control_hz: 333.33, log_hz: 333.33}\n"),
            "test.yaml:1:21: key 'rates.physics_hz': expected a whole number of physics ticks, got "
            "20 s x 333.33 Hz = 6666.6 ticks");
  EXPECT_EQ(errorOf("name: t\n", {"rates.log_hz=2000"}),
            "--set rates.log_hz=2000: key 'rates.log_hz': expected a rate that is physics_hz "
            "(1000 Hz) divided by a whole number of ticks, got 2000 Hz (0.5 ticks)");
}

// Item 7: gains are checked in the loader, at the gain's key, against the gain table.
TEST(ScenarioLoader, GainDomainsAreCheckedAtTheGainsKey) {
  EXPECT_EQ(errorOf("name: t\n", {"controller.gains.max_tilt_rad=2"}),
            "--set controller.gains.max_tilt_rad=2: key 'controller.gains.max_tilt_rad': expected "
            "a number in (0, 1.5708), got \"2\"");
  EXPECT_EQ(errorOf("controller:\n  name: lqr\n  gains: {r_thrust_1_N2: 0}\n"),
            "test.yaml:3:26: key 'controller.gains.r_thrust_1_N2': expected a number in (0, "
            "1e+06], got \"0\"");
  EXPECT_EQ(errorOf("controller: {gains: {vertical_rate_scaled_by_mass: 0.5}}\n"),
            "test.yaml:1:52: key 'controller.gains.vertical_rate_scaled_by_mass': expected 0 or "
            "1, got \"0.5\"");
  for (const ControllerEntry& entry : ControllerRegistry::builtIn().entries()) {
    for (const GainSpec& gain : entry.gains) {
      const std::string set = "controller.gains." + gain.name + "=.inf";
      const std::string e = errorOf("name: t\n", {"controller.name=" + entry.name, set});
      EXPECT_EQ(e.rfind("--set " + set + ": key 'controller.gains." + gain.name + "'", 0), 0u) << e;
    }
  }
  EXPECT_EQ(errorOf("name: t\n", {"controller.gains.k_z=1"}),
            "--set controller.gains.k_z=1: key 'controller.gains.k_z': unknown key (see "
            "worlds/README.md for the schema); did you mean 'k_z_N'?");
}

}  // namespace
}  // namespace slungsim
