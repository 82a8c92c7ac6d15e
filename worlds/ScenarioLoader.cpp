#include "worlds/ScenarioLoader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/SlungPayload.hpp"
#include "worlds/AeroSection.hpp"
#include "worlds/References.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// Applies one "a.b.c=value" override; `value` is parsed as YAML (numbers, bools, lists).
void applyOverride(YAML::Node& root, const std::string& assignment, YamlDocument& doc) {
  const auto eq = assignment.find('=');
  const std::string origin = "--set " + assignment;
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(origin, "", "expected key.path=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::vector<std::string> parts = splitPath(key);
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    throw ScenarioError(origin, key, "empty path segment");
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin, key, std::string("value is not valid YAML: ") + e.msg);
  }
  // yaml-cpp's Node::operator= assigns through to the referenced node; rebinding the cursor
  // must use reset().
  YAML::Node node;
  node.reset(root);
  // A numeric segment indexes an existing list; the list itself is given as a whole value.
  auto element = [&](const YAML::Node& list, std::size_t i) {
    std::string parent = parts[0];
    for (std::size_t j = 1; j < i; ++j) parent += "." + parts[j];
    if (!list.IsSequence()) {
      throw ScenarioError(origin, key,
                          "'" + parent + "' is not a list here; set the whole list, e.g. --set " +
                              parent + "=[{...}]");
    }
    const std::size_t index = std::stoul(parts[i]);
    if (index >= list.size()) {
      throw ScenarioError(origin, key,
                          "list index " + parts[i] + " out of range ('" + parent + "' has " +
                              std::to_string(list.size()) + " elements)");
    }
    return index;
  };
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (i > 0 && isIndex(parts[i])) {
      next.reset(node[element(node, i)]);
    } else {
      if (!node.IsMap() && !node.IsNull() && node.IsDefined()) {
        throw ScenarioError(origin, key, "'" + parts[i - 1] + "' is not a mapping");
      }
      next.reset(node[parts[i]]);
      if (!next.IsDefined() || next.IsNull()) {
        node[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next.reset(node[parts[i]]);
      }
    }
    node.reset(next);
  }
  if (parts.size() > 1 && isIndex(parts.back())) {
    node[element(node, parts.size() - 1)] = value;
  } else {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw ScenarioError(origin, key, "parent is not a mapping");
    }
    node[parts.back()] = value;
  }
  doc.overrides[key] = origin;
}

void readRates(YamlSection& root, SimulationParams& sim) {
  YamlSection r = root.section("rates");
  sim.rates.physics_rate_hz = r.number("physics_hz", 1000.0, NumberRule::positive());
  auto ticks = [&](const std::string& key, double fallback_hz) {
    const double hz = r.number(key, fallback_hz, NumberRule::positive());
    const double ratio = sim.rates.physics_rate_hz / hz;
    const double whole = std::round(ratio);
    if (whole < 1 || std::abs(ratio - whole) > 1e-9 * ratio) {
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

void readVehicle(YamlSection& root, VehicleParams& v) {
  YamlSection s = root.section("vehicle");
  v.mass_kg = s.number("mass_kg", v.mass_kg, NumberRule::positive());
  v.inertia_B_kgm2 = s.vector3("inertia_kgm2", v.inertia_B_kgm2);
  if (!(v.inertia_B_kgm2.array() > 0).all()) {
    s.fail("inertia_kgm2", "expected three numbers > 0 (Ixx, Iyy, Izz)");
  }
  YamlSection r = s.section("rotors");
  RotorParams& p = v.rotors;
  p.arm_length_m = r.number("arm_length_m", p.arm_length_m, NumberRule::positive());
  p.max_thrust_N = r.number("max_thrust_N", p.max_thrust_N, NumberRule::positive());
  p.motor_time_constant_s =
      r.number("motor_time_constant_s", p.motor_time_constant_s, NumberRule::nonNegative());
  p.yaw_moment_per_thrust_m =
      r.number("yaw_moment_per_thrust_m", p.yaw_moment_per_thrust_m, NumberRule::positive());
  p.thrust_coefficient_N_s2 =
      r.number("thrust_coefficient_N_s2", p.thrust_coefficient_N_s2, NumberRule::positive());
  r.finish();
  s.finish();
}

void readPayload(YamlSection& root, PayloadParams& p) {
  YamlSection s = root.section("payload");
  p.mass_kg = s.number("mass_kg", p.mass_kg, NumberRule::positive());
  p.rod_length_m = s.number("rod_length_m", p.rod_length_m, NumberRule::positive());
  p.rod_mass_kg = s.number("rod_mass_kg", p.rod_mass_kg, NumberRule::nonNegative());
  p.bob_radius_m = s.number("bob_radius_m", p.bob_radius_m, NumberRule::nonNegative());
  p.hinge_offset_m = s.number("hinge_offset_m", p.hinge_offset_m, NumberRule::nonNegative());
  p.beta_enabled = s.boolean("beta_enabled", p.beta_enabled);
  p.bearing_friction_Nm_s =
      s.number("bearing_friction_Nm_s", p.bearing_friction_Nm_s, NumberRule::nonNegative());
  YamlSection lim = s.section("alpha_limit");
  p.alpha_limit_enabled = lim.boolean("enabled", p.alpha_limit_enabled);
  p.alpha_limit_rad =
      lim.number("angle_rad", p.alpha_limit_rad,
                 {[](double v) { return v > 0 && v <= M_PI; }, "a number in (0, pi]"});
  p.alpha_limit_fatal = lim.boolean("fatal", p.alpha_limit_fatal);
  lim.finish();
  s.finish();
}

void readInitial(YamlSection& root, InitialState& i) {
  YamlSection s = root.section("initial");
  const NumberRule below_half_pi{[](double v) { return std::abs(v) < M_PI / 2; },
                                 "a number in (-pi/2, pi/2)"};
  i.p_W_m = s.vector3("position_m", i.p_W_m);
  i.v_W_m_s = s.vector3("velocity_m_s", i.v_W_m_s);
  i.roll_rad = s.number("roll_rad", i.roll_rad, below_half_pi);
  i.pitch_rad = s.number("pitch_rad", i.pitch_rad, below_half_pi);
  i.yaw_rad = s.number("yaw_rad", i.yaw_rad);
  i.w_B_rad_s = s.vector3("body_rate_rad_s", i.w_B_rad_s);
  i.alpha_rad = s.number("alpha_rad", i.alpha_rad, below_half_pi);
  i.alpha_rate_rad_s = s.number("alpha_rate_rad_s", i.alpha_rate_rad_s);
  i.beta_rad = s.number("beta_rad", i.beta_rad, below_half_pi);
  i.beta_rate_rad_s = s.number("beta_rate_rad_s", i.beta_rate_rad_s);
  s.finish();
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
    const auto spec = std::find_if(entry->gains.begin(), entry->gains.end(),
                                   [&](const GainSpec& g) { return g.name == key; });
    if (spec != entry->gains.end()) c.gains[key] = gains.number(key, spec->default_value);
  }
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
  r.yaw_rad = s.number("yaw_rad", r.yaw_rad);
  // Every kind's keys are read (and validated) whatever the kind, so a world can be switched to
  // another kind with --set reference.kind=... without its other keys becoming "unknown".
  r.start_s = s.number("start_s", r.start_s, NumberRule::nonNegative());
  r.velocity_W_m_s = s.vector3("velocity_m_s", r.velocity_W_m_s);
  r.duration_s = s.number("duration_s", r.duration_s, NumberRule::positive());
  r.direction_W = s.vector3("direction", r.direction_W);
  if (!(r.direction_W.norm() > 0)) s.fail("direction", "expected a nonzero vector");
  r.v_max_m_s = s.number("v_max_m_s", r.v_max_m_s, NumberRule::positive());
  r.ramp_s = s.number("ramp_s", r.ramp_s, NumberRule::positive());
  r.hold_s = s.number("hold_s", r.hold_s, NumberRule::nonNegative());
  r.cycles = s.integer("cycles", r.cycles, 1);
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
  p.latency_control_periods = s.integer("latency_control_periods", p.latency_control_periods, 0);
  p.jitter_max_ticks = s.integer("jitter_max_ticks", p.jitter_max_ticks, 0);
  if (p.jitter_max_ticks >= control_period_ticks) {
    s.fail("jitter_max_ticks", "expected fewer ticks than the control period (" +
                                   std::to_string(control_period_ticks) + " ticks)");
  }
  s.finish();
}

void readLimits(YamlSection& root, DivergenceLimits& l) {
  YamlSection s = root.section("limits");
  l.max_distance_m = s.number("max_distance_m", l.max_distance_m, NumberRule::positive());
  l.max_speed_m_s = s.number("max_speed_m_s", l.max_speed_m_s, NumberRule::positive());
  l.max_body_rate_rad_s =
      s.number("max_body_rate_rad_s", l.max_body_rate_rad_s, NumberRule::positive());
  s.finish();
}

Scenario parse(YAML::Node root_node, const std::string& file,
               const std::vector<std::string>& overrides) {
  auto doc = std::make_shared<YamlDocument>();
  doc->file = file;
  if (!root_node || root_node.IsNull()) root_node = YAML::Node(YAML::NodeType::Map);
  if (!root_node.IsMap()) throw ScenarioError(file, "", "expected a mapping at the top level");
  for (const std::string& o : overrides) applyOverride(root_node, o, *doc);
  YamlSection root(root_node, "", doc);
  Scenario sc;
  sc.source_path = file;
  sc.overrides = overrides;
  sc.name = root.text("name", fs::path(file).stem().string());
  sc.description = root.text("description", "");
  SimulationParams& sim = sc.setup.sim;
  sim.duration_s = root.number("duration_s", sim.duration_s, NumberRule::positive());
  sim.gravity_m_s2 = root.number("gravity_m_s2", sim.gravity_m_s2, NumberRule::nonNegative());
  sim.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0));
  readRates(root, sim);
  readVehicle(root, sc.setup.vehicle);
  readPayload(root, sc.setup.payload);
  readInitial(root, sc.setup.initial);
  readController(root, sc.controller);
  readReference(root, sc.reference);
  readNoise(root, sim.input_noise);
  readLimits(root, sim.limits);
  readSensors(root, sc.setup.sensors, sim.rates.control_period_ticks);
  readAeroSections(root, sc.aero);
  root.finish();
  // Cross-field checks the individual keys cannot make.
  const double ticks = sim.duration_s * sim.rates.physics_rate_hz;
  if (std::abs(ticks - std::round(ticks)) > 1e-6 * std::max(1.0, ticks)) {
    root.fail("duration_s", "expected a whole number of physics ticks");
  }
  if (sc.setup.payload.alpha_limit_enabled &&
      std::abs(sc.setup.initial.alpha_rad + sc.setup.initial.pitch_rad) >=
          sc.setup.payload.alpha_limit_rad) {
    root.fail("initial",
              "the initial rod angle relative to the body is beyond payload.alpha_limit");
  }
  return sc;
}

}  // namespace

Scenario ScenarioLoader::loadString(const std::string& yaml, const std::string& name,
                                    const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(
        name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), "",
        "YAML syntax error: " + e.msg);
  }
  return parse(root, name, overrides);
}

Scenario ScenarioLoader::loadFile(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) {
    throw ScenarioError(path, "", "cannot open scenario file (no such file or not readable)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return loadString(text.str(), path, overrides);
}

std::vector<std::string> ScenarioLoader::shippedWorlds() {
  std::vector<std::string> worlds;
  for (const auto& entry : fs::directory_iterator(SLUNGSIM_WORLDS_DIR)) {
    if (entry.path().extension() == ".yaml") worlds.push_back(entry.path().string());
  }
  std::sort(worlds.begin(), worlds.end());
  return worlds;
}

std::string ScenarioLoader::resolve(const std::string& argument) {
  if (fs::exists(argument)) return argument;
  const fs::path shipped = fs::path(SLUNGSIM_WORLDS_DIR) / (argument + ".yaml");
  if (argument.find('/') == std::string::npos && fs::exists(shipped)) return shipped.string();
  return argument;  // loadFile reports it missing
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
