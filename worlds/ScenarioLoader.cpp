#include "worlds/ScenarioLoader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/SlungPayload.hpp"
#include "worlds/AeroSection.hpp"
#include "worlds/InputText.hpp"
#include "worlds/PayloadSection.hpp"
#include "worlds/References.hpp"
#include "worlds/ScenarioText.hpp"
#include "worlds/VehicleSection.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

// Limits on the work one run may ask for (documented in worlds/README.md).
constexpr double kMaxDuration_s = 1e7;
constexpr double kMaxPhysicsRate_hz = 1e6;
constexpr double kMaxTicks = 1e9;
constexpr int kMaxLatencyPeriods = 1000;
constexpr int kMaxSawtoothCycles = 1000000;
const NumberRule kTilt = NumberRule::open(-M_PI / 2, M_PI / 2);
const NumberRule kHeading = NumberRule::between(-2 * M_PI, 2 * M_PI);

void readRates(YamlSection& root, SimulationParams& sim) {
  YamlSection r = root.section("rates");
  sim.rates.physics_rate_hz =
      r.number("physics_hz", 1000.0, NumberRule::positive(kMaxPhysicsRate_hz));
  auto ticks = [&](const std::string& key, double fallback_hz) {
    const double hz = r.number(key, fallback_hz, NumberRule::positive(kMaxPhysicsRate_hz));
    const double ratio = sim.rates.physics_rate_hz / hz;
    const double whole = std::round(ratio);
    if (whole < 1 || whole > kMaxTicks || std::abs(ratio - whole) > 1e-9 * ratio) {
      std::ostringstream msg;
      msg << "expected a rate that is physics_hz (" << sim.rates.physics_rate_hz
          << " Hz) divided by a whole number of ticks, got " << hz << " Hz (" << ratio << " ticks)";
      r.fail(key, msg.str());
    }
    return static_cast<int>(whole);
  };
  sim.rates.control_period_ticks = ticks("control_hz", 250.0);
  sim.rates.log_period_ticks = ticks("log_hz", 100.0);
  r.finish();
}

void readInitial(YamlSection& root, InitialState& i) {
  YamlSection s = root.section("initial");
  i.p_W_m = s.vector3("position_m", i.p_W_m);
  i.v_W_m_s = s.vector3("velocity_m_s", i.v_W_m_s);
  i.roll_rad = s.number("roll_rad", i.roll_rad, kTilt);
  i.pitch_rad = s.number("pitch_rad", i.pitch_rad, kTilt);
  i.yaw_rad = s.number("yaw_rad", i.yaw_rad, kHeading);
  i.w_B_rad_s = s.vector3("body_rate_rad_s", i.w_B_rad_s);
  i.alpha_rad = s.number("alpha_rad", i.alpha_rad, kTilt);
  i.alpha_rate_rad_s = s.number("alpha_rate_rad_s", i.alpha_rate_rad_s);
  i.beta_rad = s.number("beta_rad", i.beta_rad, kTilt);
  i.beta_rate_rad_s = s.number("beta_rate_rad_s", i.beta_rate_rad_s);
  i.load_distance_m = s.number("load_distance_m", i.load_distance_m, NumberRule::positive());
  s.finish();
}

/// A gain, checked against its domain in the controller's gain table at the gain's key.
double readGain(YamlSection& gains, const GainSpec& spec) {
  const GainDomain& d = spec.domain;
  const double v = gains.number(spec.name, spec.default_value, {d.lo, d.hi, d.lo_open, d.hi_open});
  if (!d.accepts(v)) {
    gains.fail(spec.name,
               "expected " + d.expectation() + ", got \"" + gains.written(spec.name) + "\"");
  }
  return v;
}

void readController(YamlSection& root, ControllerChoice& c) {
  YamlSection s = root.section("controller");
  const auto& registry = ControllerRegistry::builtIn();
  std::vector<std::string> names;
  for (const auto& e : registry.entries()) names.push_back(e.name);
  c.name = s.text("name", c.name, names);
  // `--set controller.name=X` switches the law: the file's preset and gains belong to the law it
  // named and are dropped; presets and gains given with --set still apply (and are validated).
  const bool switched = s.overridden("name");
  const ControllerEntry* entry = registry.find(c.name);
  std::vector<std::string> presets;
  for (const auto& [preset, unused] : entry->presets) presets.push_back(preset);
  if (switched && !s.overridden("preset")) {
    s.ignore("preset");
  } else {
    c.preset = s.text("preset", "", presets.empty() ? std::vector<std::string>{"(none)"} : presets);
  }
  YamlSection gains = s.section("gains");
  for (const std::string& key : gains.keys()) {
    if (switched && !gains.overridden(key)) {
      gains.ignore(key);
      continue;
    }
    if (const GainSpec* spec = entry->gain(key)) c.gains[key] = readGain(gains, *spec);
  }
  std::vector<std::string> gain_names;
  for (const GainSpec& g : entry->gains) gain_names.push_back(g.name);
  gains.addKnownKeys(gain_names);
  gains.finish();
  s.finish();
  try {
    (void)entry->resolveGains(c.preset, c.gains);
  } catch (const std::invalid_argument& e) {
    s.fail("", e.what());
  }
}

void readReference(YamlSection& root, ReferenceSpec& r) {
  YamlSection s = root.section("reference");
  const std::string kind =
      s.text("kind", "setpoint", {"setpoint", "constant-velocity", "sawtooth-velocity"});
  r.kind = kind == "setpoint"            ? ReferenceSpec::Kind::Setpoint
           : kind == "constant-velocity" ? ReferenceSpec::Kind::ConstantVelocity
                                         : ReferenceSpec::Kind::SawtoothVelocity;
  r.position_W_m = s.vector3("position_m", r.position_W_m);
  r.yaw_rad = s.number("yaw_rad", r.yaw_rad, kHeading);
  // Every kind's keys are read (and validated) whatever the kind, so a world can be switched to
  // another kind with --set reference.kind=... without its other keys becoming "unknown".
  r.start_s = s.number("start_s", r.start_s, NumberRule::nonNegative(kMaxDuration_s));
  r.velocity_W_m_s = s.vector3("velocity_m_s", r.velocity_W_m_s);
  NumberRule until_stop = NumberRule::positive(kMaxDuration_s);
  until_stop.allow_infinity = true;  // .inf: never stops
  r.duration_s = s.number("duration_s", r.duration_s, until_stop);
  r.direction_W = s.vector3("direction", r.direction_W);
  if (!(r.direction_W.norm() > 0)) s.fail("direction", "expected a nonzero vector");
  r.v_max_m_s = s.number("v_max_m_s", r.v_max_m_s, NumberRule::positive());
  r.ramp_s = s.number("ramp_s", r.ramp_s, NumberRule::positive());
  r.hold_s = s.number("hold_s", r.hold_s, NumberRule::nonNegative());
  r.cycles = s.integer("cycles", r.cycles, 1, kMaxSawtoothCycles);
  s.finish();
}

void readNoise(YamlSection& root, InputNoiseParams& n) {
  YamlSection s = root.section("input_noise");
  n.thrust_variance_N2 =
      s.number("thrust_variance_N2", n.thrust_variance_N2, NumberRule::nonNegative());
  n.torque_variance_Nm2 =
      s.number("torque_variance_Nm2", n.torque_variance_Nm2, NumberRule::nonNegative());
  s.finish();
}

void readSensors(YamlSection& root, SensorParams& p, int control_period_ticks) {
  YamlSection s = root.section("sensors");
  p.alpha_noise_rad = s.number("alpha_noise_rad", p.alpha_noise_rad, NumberRule::nonNegative());
  p.alpha_bias_rad = s.number("alpha_bias_rad", p.alpha_bias_rad);
  p.alpha_rate_noise_rad_s =
      s.number("alpha_rate_noise_rad_s", p.alpha_rate_noise_rad_s, NumberRule::nonNegative());
  p.alpha_rate_bias_rad_s = s.number("alpha_rate_bias_rad_s", p.alpha_rate_bias_rad_s);
  p.position_noise_m = s.number("position_noise_m", p.position_noise_m, NumberRule::nonNegative());
  p.velocity_noise_m_s =
      s.number("velocity_noise_m_s", p.velocity_noise_m_s, NumberRule::nonNegative());
  p.attitude_noise_rad =
      s.number("attitude_noise_rad", p.attitude_noise_rad, NumberRule::nonNegative());
  p.body_rate_noise_rad_s =
      s.number("body_rate_noise_rad_s", p.body_rate_noise_rad_s, NumberRule::nonNegative());
  p.latency_control_periods =
      s.integer("latency_control_periods", p.latency_control_periods, 0, kMaxLatencyPeriods);
  // Fewer ticks than the control period (rates.control_hz).
  p.jitter_max_ticks =
      s.integer("jitter_max_ticks", p.jitter_max_ticks, 0, control_period_ticks - 1);
  s.finish();
}

void readLimits(YamlSection& root, DivergenceLimits& l) {
  YamlSection s = root.section("limits");
  l.max_distance_m = s.number("max_distance_m", l.max_distance_m, NumberRule::positive());
  l.max_speed_m_s = s.number("max_speed_m_s", l.max_speed_m_s, NumberRule::positive());
  l.max_body_rate_rad_s =
      s.number("max_body_rate_rad_s", l.max_body_rate_rad_s, NumberRule::positive());
  NumberRule touchdown = NumberRule::nonNegative();
  touchdown.allow_infinity = true;  // .inf: never crash
  l.max_touchdown_speed_m_s =
      s.number("max_touchdown_speed_m_s", l.max_touchdown_speed_m_s, touchdown);
  l.max_load_touchdown_speed_m_s =
      s.number("max_load_touchdown_speed_m_s", l.max_load_touchdown_speed_m_s, touchdown);
  s.finish();
}

/// A run may not ask for more than kMaxTicks physics steps, and must be a whole number of them.
void checkRunLength(YamlSection& root, const SimulationParams& sim) {
  const double ticks = sim.duration_s * sim.rates.physics_rate_hz;
  YamlSection rates = root.section("rates");
  const bool blame_rate = !root.has("duration_s") && rates.has("physics_hz");
  auto fail = [&](const std::string& message) {
    if (blame_rate) rates.fail("physics_hz", message);
    root.fail("duration_s", message);
  };
  if (ticks > kMaxTicks) {
    fail("expected duration_s x rates.physics_hz <= " + numberText(kMaxTicks) +
         " physics ticks, got " + numberText(sim.duration_s) + " s x " +
         numberText(sim.rates.physics_rate_hz) + " Hz = " + numberText(ticks) + " ticks");
  }
  if (std::abs(ticks - std::round(ticks)) > 1e-6 * std::max(1.0, ticks)) {
    fail("expected a whole number of physics ticks, got " + numberText(sim.duration_s) + " s x " +
         numberText(sim.rates.physics_rate_hz) + " Hz = " + numberText(ticks) + " ticks");
  }
}

/// The start must lie inside the hinge stop, and a locked beta hinge cannot start deflected.
void checkInitialAngles(YamlSection& root, const SimulationSetup& setup) {
  const PayloadParams& p = setup.payload;
  const InitialState& i = setup.vehicles[0].initial;
  YamlSection initial = root.section("initial");
  const double relative_rad = i.alpha_rad + i.pitch_rad;
  if (p.alpha_limit_enabled && std::abs(relative_rad) >= p.alpha_limit_rad) {
    const std::string message =
        "expected |initial.alpha_rad + initial.pitch_rad| < payload.alpha_limit.angle_rad (" +
        numberText(p.alpha_limit_rad) + " rad; the rod would start beyond its stop), got " +
        numberText(i.alpha_rad) + " + " + numberText(i.pitch_rad) + " = " +
        numberText(relative_rad) + " rad";
    if (initial.has("alpha_rad")) initial.fail("alpha_rad", message);
    if (initial.has("pitch_rad")) initial.fail("pitch_rad", message);
    root.section("payload").section("alpha_limit").fail("angle_rad", message);
  }
  if (initial.has("load_distance_m")) {
    if (p.kind != PayloadKind::Cable) {
      initial.fail("load_distance_m", "is a key of payload.kind cable (the start of a slack line)");
    }
    const double closest_m = SlungPayload::kCableMinDistanceFraction * p.cable.length_m;
    if (!(i.load_distance_m <= p.cable.length_m) || !(i.load_distance_m >= closest_m)) {
      const double bound_m = i.load_distance_m > p.cable.length_m ? p.cable.length_m : closest_m;
      const auto [value, bound] = distinctNumberTexts(i.load_distance_m, bound_m);
      const bool above = bound_m == p.cable.length_m;
      initial.fail("load_distance_m",
                   "expected from " + (above ? numberText(closest_m) : bound) + " m (" +
                       numberText(SlungPayload::kCableMinDistanceFraction) +
                       " x the length: the load never reaches the attachment) to "
                       "payload.length_m = " +
                       (above ? bound : numberText(p.cable.length_m)) + " m, got " + value + " m");
    }
  }
  if (p.kind == PayloadKind::Rod && !p.beta_enabled) {
    for (const std::string key : {"beta_rad", "beta_rate_rad_s"}) {
      const double v = key == "beta_rad" ? i.beta_rad : i.beta_rate_rad_s;
      if (v != 0.0) {
        initial.fail(key,
                     "expected 0 while payload.beta_enabled is false (the beta hinge is "
                     "locked), got \"" +
                         initial.written(key) + "\"");
      }
    }
  }
}

Scenario parse(YAML::Node root_node, const std::string& file,
               const std::vector<std::string>& overrides) {
  auto doc = std::make_shared<YamlDocument>();
  doc->file = file;
  for (const std::string& o : overrides) applyOverride(root_node, o, *doc);
  YamlSection root(root_node, "", doc);
  Scenario sc;
  sc.source_path = file;
  sc.overrides = overrides;
  sc.name = root.text("name", fs::path(file).stem().string());
  sc.description = root.text("description", "");
  SimulationParams& sim = sc.setup.sim;
  sim.duration_s = root.number("duration_s", sim.duration_s, NumberRule::positive(kMaxDuration_s));
  sim.gravity_m_s2 = root.number("gravity_m_s2", sim.gravity_m_s2, NumberRule::nonNegative(100));
  sim.seed = root.unsignedInteger("seed", 1);
  readRates(root, sim);
  readVehicleSection(root, sc.setup.vehicles[0].params);
  readPayloadSection(root, sc.setup.payload);
  readInitial(root, sc.setup.vehicles[0].initial);
  readController(root, sc.controller);
  readReference(root, sc.reference);
  readNoise(root, sim.input_noise);
  readLimits(root, sim.limits);
  readSensors(root, sc.setup.sensors, sim.rates.control_period_ticks);
  readAeroSections(root, sc.setup.aero);
  readGroundSection(root, sim.ground);
  root.finish();
  // Cross-field checks the individual keys cannot make.
  checkRunLength(root, sim);
  checkInitialAngles(root, sc.setup);
  checkCableStiffness(root, sc.setup);
  checkGroundClearance(root, sc.setup);
  return sc;
}

}  // namespace

Scenario ScenarioLoader::loadString(const std::string& yaml, const std::string& name,
                                    const std::vector<std::string>& overrides) {
  return parse(parseScenarioText(yaml, name), name, overrides);
}

Scenario ScenarioLoader::loadFile(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  if (!isValidUtf8(path)) {
    // The path lands in summary.json and in messages, which are UTF-8.
    throw ScenarioError(printable(path), "", "the scenario path is not valid UTF-8");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) {
    throw ScenarioError(path, "", "cannot open scenario file (no such file or not readable)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return loadString(text.str(), path, overrides);
}

std::string ScenarioLoader::worldsDirectory() {
  const char* dir = std::getenv("SLUNGSIM_WORLDS_DIR");
  return dir != nullptr && *dir != '\0' ? dir : SLUNGSIM_WORLDS_DIR;
}

std::vector<std::string> ScenarioLoader::shippedWorlds() {
  std::vector<std::string> worlds;
  for (const auto& entry : fs::directory_iterator(worldsDirectory())) {
    if (entry.path().extension() == ".yaml") worlds.push_back(entry.path().string());
  }
  std::sort(worlds.begin(), worlds.end());
  return worlds;
}

std::string ScenarioLoader::resolve(const std::string& argument) {
  if (fs::exists(argument)) return argument;
  const bool is_name = argument.find('/') == std::string::npos &&
                       fs::path(argument).extension() != ".yaml" && !argument.empty();
  const fs::path shipped = fs::path(worldsDirectory()) / (argument + ".yaml");
  if (is_name && fs::exists(shipped)) return shipped.string();
  if (!is_name) return argument;  // loadFile reports it missing
  std::vector<std::string> names;
  for (const std::string& path : shippedWorlds()) names.push_back(fs::path(path).stem().string());
  throw ScenarioError(printable(argument), "",
                      "no such file, and no shipped world of that name" +
                          didYouMean(argument, names) + " (shipped worlds: " + joinNames(names) +
                          ")");
}

std::string_view toString(ReferenceSpec::Kind kind) {
  switch (kind) {
    case ReferenceSpec::Kind::Setpoint:
      return "setpoint";
    case ReferenceSpec::Kind::ConstantVelocity:
      return "constant-velocity";
    case ReferenceSpec::Kind::SawtoothVelocity:
      return "sawtooth-velocity";
  }
  return "?";
}

std::shared_ptr<const ReferenceTrajectory> makeReference(const ReferenceSpec& r) {
  switch (r.kind) {
    case ReferenceSpec::Kind::Setpoint:
      return std::make_shared<SetpointReference>(r.position_W_m, r.yaw_rad);
    case ReferenceSpec::Kind::ConstantVelocity:
      return std::make_shared<ConstantVelocityReference>(r.position_W_m, r.velocity_W_m_s,
                                                         r.start_s, r.duration_s, r.yaw_rad);
    case ReferenceSpec::Kind::SawtoothVelocity:
      return std::make_shared<SawtoothVelocityReference>(r.position_W_m, r.direction_W, r.v_max_m_s,
                                                         r.ramp_s, r.hold_s, r.cycles, r.start_s,
                                                         r.yaw_rad);
  }
  return nullptr;
}

}  // namespace slungsim
