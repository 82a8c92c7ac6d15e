// Each bad input gives its documented message (file:line:col, key path, what was expected).

#include "worlds/ScenarioLoader.hpp"

#include <gtest/gtest.h>

#include "support/LoaderErrors.hpp"

#include <cmath>

namespace slungsim {
namespace {

using testing::errorOf;

TEST(ScenarioLoader, DefaultsAreThePapersTable1) {
  const Scenario sc = ScenarioLoader::loadString("name: t\n", "test.yaml");
  EXPECT_EQ(sc.setup.vehicle.mass_kg, 0.6);
  EXPECT_EQ(sc.setup.payload.mass_kg, 0.1);
  EXPECT_EQ(sc.setup.payload.rod_length_m, 0.2);
  EXPECT_EQ(sc.setup.vehicle.rotors.arm_length_m, 0.16);
  EXPECT_EQ(sc.setup.initial.p_W_m, Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(sc.setup.initial.pitch_rad, 0.1);
  EXPECT_EQ(sc.setup.initial.alpha_rad, 0.1);
  EXPECT_EQ(sc.reference.position_W_m, Eigen::Vector3d(2, 0, 5));
  EXPECT_EQ(sc.setup.sim.rates.control_period_ticks, 4);
  EXPECT_EQ(sc.setup.sim.rates.log_period_ticks, 10);
}

TEST(ScenarioLoader, UnknownKeyNamesLineColumnAndPath) {
  EXPECT_EQ(errorOf("name: t\npayload:\n  mass_kg: 0.1\n  colour: red\n"),
            "test.yaml:4:3: key 'payload.colour': unknown key (see worlds/README.md for the "
            "schema)");
}

TEST(ScenarioLoader, WrongTypeSaysWhatWasExpected) {
  EXPECT_EQ(
      errorOf("vehicle:\n  mass_kg: heavy\n"),
      "test.yaml:2:12: key 'vehicle.mass_kg': expected a number in (0, 1e+06], got \"heavy\"");
  EXPECT_EQ(errorOf("initial:\n  position_m: [1, 2]\n"),
            "test.yaml:2:15: key 'initial.position_m': expected a list of 3 numbers [x, y, z], "
            "each a number in [-1e+06, 1e+06], got a list");
}

TEST(ScenarioLoader, NegativeMassAndZeroRodLengthAreRejected) {
  EXPECT_EQ(errorOf("payload:\n  mass_kg: -0.1\n"),
            "test.yaml:2:12: key 'payload.mass_kg': expected a number in (0, 1e+06], got \"-0.1\"");
  EXPECT_EQ(errorOf("payload:\n  rod_length_m: 0\n"),
            "test.yaml:2:17: key 'payload.rod_length_m': expected a number in (0, 1e+06], got "
            "\"0\"");
}

TEST(ScenarioLoader, ControlPeriodMustBeAWholeNumberOfTicks) {
  EXPECT_EQ(errorOf("rates: {physics_hz: 1000, control_hz: 300}\n"),
            "test.yaml:1:39: key 'rates.control_hz': expected a rate that is physics_hz (1000 Hz) "
            "divided by a whole number of ticks, got 300 Hz (3.33333 ticks)");
  const Scenario ok =
      ScenarioLoader::loadString("rates: {physics_hz: 2000, control_hz: 500}\n", "t");
  EXPECT_EQ(ok.setup.sim.rates.control_period_ticks, 4);
}

TEST(ScenarioLoader, YamlSyntaxErrorHasAPosition) {
  const std::string e = errorOf("payload: {mass_kg: 0.1\nname: x\n");
  EXPECT_EQ(e.rfind("test.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(ScenarioLoader, MissingFileIsAScenarioError) {
  try {
    ScenarioLoader::loadFile("/nonexistent/world.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/world.yaml: cannot open scenario file (no such file or not readable)");
  }
}

TEST(ScenarioLoader, UnknownControllerListsTheKnownOnes) {
  const std::string e = errorOf("controller:\n  name: magic\n");
  EXPECT_EQ(e.rfind("test.yaml:2:9: key 'controller.name': expected one of ", 0), 0u) << e;
  EXPECT_NE(e.find("sliding-mode"), std::string::npos);
}

TEST(ScenarioLoader, UnknownGainIsRejected) {
  EXPECT_EQ(errorOf("controller:\n  name: sliding-mode\n  gains: {k_q: 1}\n"),
            "test.yaml:3:11: key 'controller.gains.k_q': unknown key (see worlds/README.md for "
            "the schema)");
}

TEST(ScenarioLoader, SetOverridesAreValidatedAndNamedInErrors) {
  const Scenario sc = ScenarioLoader::loadString(
      "payload:\n  mass_kg: 0.1\n", "t", {"payload.mass_kg=0.25", "initial.position_m=[1,2,3]"});
  EXPECT_EQ(sc.setup.payload.mass_kg, 0.25);
  EXPECT_EQ(sc.setup.initial.p_W_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(errorOf("name: t\n", {"payload.mass_kg=-1"}),
            "--set payload.mass_kg=-1: key 'payload.mass_kg': expected a number in (0, 1e+06], got "
            "\"-1\"");
  EXPECT_EQ(errorOf("name: t\n", {"payload.mas_kg=1"}),
            "--set payload.mas_kg=1: key 'payload.mas_kg': unknown key (see worlds/README.md for "
            "the schema); did you mean 'mass_kg'?");
  EXPECT_EQ(errorOf("name: t\n", {"payload.mass_kg"}),
            "--set payload.mass_kg: expected key.path=value");
}

TEST(ScenarioLoader, SwitchingTheControllerWithSetDropsTheFilesGainsButKeepsSetGains) {
  // GIVEN a file with sliding-mode gains and a preset
  const std::string yaml =
      "controller:\n  name: sliding-mode\n  preset: paper-literal\n  gains: {k_z_N: 0.5}\n";
  // WHEN --set switches the law, THEN the file's sliding-mode gains and preset are dropped
  const Scenario sc = ScenarioLoader::loadString(yaml, "t", {"controller.name=pid-cascade"});
  EXPECT_EQ(sc.controller.name, "pid-cascade");
  EXPECT_TRUE(sc.controller.preset.empty());
  EXPECT_TRUE(sc.controller.gains.empty());
  // ... gains given with --set apply to the new law and are validated against it
  const Scenario lqr = ScenarioLoader::loadString(
      yaml, "t", {"controller.name=lqr", "controller.gains.q_ex_1_m2=2"});
  EXPECT_EQ(lqr.controller.gains.at("q_ex_1_m2"), 2.0);
  EXPECT_EQ(errorOf(yaml, {"controller.name=lqr", "controller.gains.k_z_N=2"}),
            "--set controller.gains.k_z_N=2: key 'controller.gains.k_z_N': unknown key (see "
            "worlds/README.md for the schema)");
  // ... while without a switch the file's gains must fit its law
  EXPECT_EQ(ScenarioLoader::loadString(yaml, "t").controller.gains.at("k_z_N"), 0.5);
}

TEST(ScenarioLoader, SetIndexesExistingListsAndNamesMissingOnes) {
  const std::string yaml = "wind:\n  gusts:\n    - {onset_s: 1, duration_s: 2}\n";
  // An element of an existing list can be overridden ...
  EXPECT_EQ(ScenarioLoader::loadString(yaml, "t", {"wind.gusts.0.onset_s=4"})
                .setup.aero.wind.gusts.at(0)
                .onset_s,
            4.0);
  // ... an index past its end, or into a list the file does not have, is a clear error
  EXPECT_EQ(errorOf(yaml, {"wind.gusts.3.onset_s=4"}),
            "--set wind.gusts.3.onset_s=4: key 'wind.gusts.3.onset_s': list index 3 out of range "
            "('wind.gusts' has 1 elements)");
  EXPECT_EQ(errorOf("name: t\n", {"wind.gusts.0.onset_s=4"}),
            "--set wind.gusts.0.onset_s=4: key 'wind.gusts.0.onset_s': 'wind.gusts' is not a list "
            "here; set the whole list, e.g. --set wind.gusts=[{...}]");
}

TEST(ScenarioLoader, ReferenceKindCanBeSwitchedWithSet) {
  const std::string yaml = "reference:\n  kind: sawtooth-velocity\n  v_max_m_s: 4\n  ramp_s: 2\n";
  const Scenario sc = ScenarioLoader::loadString(yaml, "t", {"reference.kind=setpoint"});
  EXPECT_EQ(sc.reference.kind, ReferenceSpec::Kind::Setpoint);
  EXPECT_EQ(
      errorOf(yaml, {"reference.ramp_s=0"}),
      "--set reference.ramp_s=0: key 'reference.ramp_s': expected a number in (0, 1e+06], got "
      "\"0\"");
}

TEST(ScenarioLoader, InitialRodBeyondTheStopIsRejected) {
  const std::string e = errorOf("initial: {alpha_rad: 0.7, pitch_rad: 0.2}\n");
  EXPECT_EQ(e,
            "test.yaml:1:22: key 'initial.alpha_rad': expected |initial.alpha_rad + "
            "initial.pitch_rad| < payload.alpha_limit.angle_rad (0.785398 rad; the rod would start "
            "beyond its stop), got 0.7 + 0.2 = 0.9 rad");
}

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

// Every number key the loader reads, with a value of its kind.
const std::vector<std::string>& numberKeys() {
  static const std::vector<std::string> keys = {"duration_s",
                                                "gravity_m_s2",
                                                "rates.physics_hz",
                                                "rates.control_hz",
                                                "rates.log_hz",
                                                "vehicle.mass_kg",
                                                "vehicle.rotors.arm_length_m",
                                                "vehicle.rotors.max_thrust_N",
                                                "vehicle.rotors.motor_time_constant_s",
                                                "vehicle.rotors.yaw_moment_per_thrust_m",
                                                "vehicle.rotors.thrust_coefficient_N_s2",
                                                "payload.mass_kg",
                                                "payload.rod_length_m",
                                                "payload.rod_mass_kg",
                                                "payload.bob_radius_m",
                                                "payload.hinge_offset_m",
                                                "payload.bearing_friction_Nm_s",
                                                "payload.alpha_limit.angle_rad",
                                                "initial.roll_rad",
                                                "initial.pitch_rad",
                                                "initial.yaw_rad",
                                                "initial.alpha_rad",
                                                "initial.alpha_rate_rad_s",
                                                "initial.beta_rad",
                                                "initial.beta_rate_rad_s",
                                                "reference.yaw_rad",
                                                "reference.start_s",
                                                "reference.v_max_m_s",
                                                "reference.ramp_s",
                                                "reference.hold_s",
                                                "input_noise.thrust_variance_N2",
                                                "input_noise.torque_variance_Nm2",
                                                "sensors.alpha_noise_rad",
                                                "sensors.alpha_bias_rad",
                                                "sensors.alpha_rate_noise_rad_s",
                                                "sensors.alpha_rate_bias_rad_s",
                                                "sensors.position_noise_m",
                                                "sensors.velocity_noise_m_s",
                                                "sensors.attitude_noise_rad",
                                                "sensors.body_rate_noise_rad_s",
                                                "limits.max_distance_m",
                                                "limits.max_speed_m_s",
                                                "limits.max_body_rate_rad_s",
                                                "wind.mean.speed_m_s",
                                                "wind.mean.from_azimuth_deg",
                                                "wind.turbulence.wind20ft_m_s",
                                                "wind.turbulence.altitude_m",
                                                "wind.turbulence.airspeed_m_s",
                                                "wind.turbulence.min_airspeed_m_s",
                                                "wind.shear.exponent",
                                                "wind.shear.reference_height_m",
                                                "wind.shear.roughness_length_m",
                                                "drag.air_density_kg_m3",
                                                "drag.mass_cd",
                                                "drag.mass_diameter_m",
                                                "drag.rod_cd",
                                                "drag.rod_diameter_m"};
  return keys;
}

const std::vector<std::string>& vectorKeys() {
  static const std::vector<std::string> keys = {
      "vehicle.inertia_kgm2",      "initial.position_m",
      "initial.velocity_m_s",      "initial.body_rate_rad_s",
      "reference.position_m",      "reference.velocity_m_s",
      "reference.direction",       "wind.mean.velocity_m_s",
      "wind.turbulence.sigma_m_s", "wind.turbulence.scale_length_m",
      "drag.vehicle_cd_area_m2",   "drag.rotor_drag_N_s_m"};
  return keys;
}

// Item 4: .inf, NaN and absurd magnitudes are rejected at the key, for every key.
TEST(ScenarioLoader, EveryNumberKeyRejectsNonFiniteAndHugeValues) {
  for (const std::string& key : numberKeys()) {
    for (const std::string v : {".inf", "-.inf", ".nan", "1e308"}) {
      const std::string e = errorOf("name: t\n", {key + "=" + v});
      EXPECT_EQ(e.rfind("--set " + key + "=" + v + ": key '" + key + "': expected ", 0), 0u) << e;
      EXPECT_NE(e.find("got \"" + v + "\""), std::string::npos) << e;
    }
  }
  for (const std::string& key : vectorKeys()) {
    const std::string e = errorOf("name: t\n", {key + "=[1, .inf, 1]"});
    EXPECT_EQ(e.rfind("--set " + key + "=[1, .inf, 1]: key '" + key + "': expected a list", 0), 0u)
        << e;
  }
  // The one key where .inf means something: a constant-velocity reference that never stops.
  EXPECT_EQ(ScenarioLoader::loadString("reference: {duration_s: .inf}\n", "t").reference.duration_s,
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

TEST(ScenarioLoader, WindErrorsBlameTheKeyThatIsWrong) {
  EXPECT_EQ(errorOf("name: t\n", {"wind.mean.from_azimuth_deg=1e308"}),
            "--set wind.mean.from_azimuth_deg=1e308: key 'wind.mean.from_azimuth_deg': expected a "
            "number in [-360, 360], got \"1e308\"");
  EXPECT_EQ(errorOf("name: t\n", {"wind.mean.speed_m_s=1e308"}),
            "--set wind.mean.speed_m_s=1e308: key 'wind.mean.speed_m_s': expected a number in [0, "
            "1000], got \"1e308\"");
  EXPECT_EQ(errorOf("wind:\n  turbulence: {scale_length_m: [0, 10, 10]}\n"),
            "test.yaml:2:32: key 'wind.turbulence.scale_length_m': expected all three zero "
            "(MIL-HDBK-1797 lengths) or all > 0");
}

TEST(ScenarioLoader, InitialAngleBeyondTheStopBlamesTheSetAndStatesTheLimit) {
  EXPECT_EQ(errorOf("initial:\n  alpha_rad: 0.1\n", {"initial.alpha_rad=1.0"}),
            "--set initial.alpha_rad=1.0: key 'initial.alpha_rad': expected |initial.alpha_rad + "
            "initial.pitch_rad| < payload.alpha_limit.angle_rad (0.785398 rad; the rod would start "
            "beyond its stop), got 1 + 0.1 = 1.1 rad");
  EXPECT_NE(errorOf("payload: {alpha_limit: {angle_rad: 0.1}}\n")
                .find("test.yaml:1:36: key 'payload.alpha_limit.angle_rad': expected"),
            std::string::npos);
}

// Item 10: a locked beta hinge cannot start deflected; the input used to be ignored.
TEST(ScenarioLoader, LockedBetaHingeRejectsAnInitialBeta) {
  EXPECT_EQ(errorOf("initial: {beta_rad: 0.1}\n"),
            "test.yaml:1:21: key 'initial.beta_rad': expected 0 while payload.beta_enabled is "
            "false (the beta hinge is locked), got \"0.1\"");
  EXPECT_NE(errorOf("name: t\n", {"initial.beta_rate_rad_s=0.5"})
                .find("--set initial.beta_rate_rad_s=0.5: key 'initial.beta_rate_rad_s': expected "
                      "0 while payload.beta_enabled is false"),
            std::string::npos);
  const Scenario sc = ScenarioLoader::loadString(
      "payload: {beta_enabled: true}\ninitial: {beta_rad: 0.1, beta_rate_rad_s: 0.5}\n", "t");
  EXPECT_EQ(sc.setup.initial.beta_rad, 0.1);
}

TEST(ScenarioLoader, MisspeltNamesGetSuggestions) {
  EXPECT_NE(errorOf("controller: {name: slidingmode}\n").find("; did you mean 'sliding-mode'?"),
            std::string::npos);
  EXPECT_NE(errorOf("paylod: {mass_kg: 1}\n")
                .find("key 'paylod': unknown key (see "
                      "worlds/README.md for the schema); did you mean "
                      "'payload'?"),
            std::string::npos);
  try {
    ScenarioLoader::resolve("hovr");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("hovr: no such file, and no shipped world of that name; did you mean "
                         "'hover'? (shipped worlds: abrupt-stop-no-feedback, abrupt-stop,",
                         0),
              0u)
        << what;
  }
}

TEST(ScenarioLoader, ScenarioPathMustBeUtf8) {
  try {
    ScenarioLoader::loadFile("/tmp/bad\xff.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp/bad\\xff.yaml: the scenario path is not valid UTF-8");
  }
}

}  // namespace
}  // namespace slungsim
