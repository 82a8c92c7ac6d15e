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
#include "worlds/ScenarioKeys.hpp"
#include "worlds/ScenarioText.hpp"
#include "worlds/VehicleSection.hpp"
#include "worlds/WaypointReference.hpp"
#include "worlds/YamlSection.hpp"

namespace slungsim {
namespace {

namespace fs = std::filesystem;

/// A run may not ask for more than kMaxTicks physics steps, and must be a whole number of them.
void checkRunLength(YamlSection& root, const SimulationParams& sim) {
  const double ticks = sim.duration_s * sim.rates.physics_rate_hz;
  const std::string& duration = nameOf(simulationKeys(), &SimulationParams::duration_s);
  const std::string& physics = nameOf(rateKeys(), &RateParams::physics_rate_hz);
  YamlSection rates = root.section(rateKeys().path);
  const bool blame_rate = !root.has(duration) && rates.has(physics);
  auto fail = [&](const std::string& message) {
    if (blame_rate) rates.fail(physics, message);
    root.fail(duration, message);
  };
  const std::string product = numberText(sim.duration_s) + " s x " +
                              numberText(sim.rates.physics_rate_hz) + " Hz = " + numberText(ticks) +
                              " ticks";
  if (ticks > kMaxTicks) {
    fail("expected " + duration + " x " + rates.keyPath(physics) + " <= " + numberText(kMaxTicks) +
         " physics ticks, got " + product);
  }
  if (std::abs(ticks - std::round(ticks)) > 1e-6 * std::max(1.0, ticks)) {
    fail("expected a whole number of physics ticks, got " + product);
  }
}

/// A slack cable's start lies between the closest the load may come and the cable's length.
void checkLoadDistance(YamlSection& initial, const SimulationSetup& setup) {
  const PayloadParams& p = setup.payload;
  const InitialState& i = setup.vehicles[0].initial;
  const std::string& key = nameOf(initialKeys(), &InitialState::load_distance_m);
  if (!initial.has(key)) return;
  if (p.kind != PayloadKind::Cable) {
    initial.fail(key, "is a key of payload.kind cable (the start of a slack line)");
  }
  const double closest_m = SlungPayload::kCableMinDistanceFraction * p.cable.length_m;
  if (!(i.load_distance_m <= p.cable.length_m) || !(i.load_distance_m >= closest_m)) {
    const double bound_m = i.load_distance_m > p.cable.length_m ? p.cable.length_m : closest_m;
    const auto [value, bound] = distinctNumberTexts(i.load_distance_m, bound_m);
    const bool above = bound_m == p.cable.length_m;
    initial.fail(key, "expected from " + (above ? numberText(closest_m) : bound) + " m (" +
                          numberText(SlungPayload::kCableMinDistanceFraction) +
                          " x the length: the load never reaches the attachment) to " +
                          pathOf(cableKeys(), &CableParams::length_m) + " = " +
                          (above ? bound : numberText(p.cable.length_m)) + " m, got " + value +
                          " m");
  }
}

/// The start must lie inside the hinge stop, and a locked beta hinge cannot start deflected.
void checkInitialAngles(YamlSection& root, const SimulationSetup& setup) {
  const PayloadParams& p = setup.payload;
  const InitialState& i = setup.vehicles[0].initial;
  const KeyTable<InitialState>& keys = initialKeys();
  YamlSection initial = vehicleScope(root).section(keys.path);
  const double relative_rad = i.alpha_rad + i.pitch_rad;
  const std::string& alpha = nameOf(keys, &InitialState::alpha_rad);
  const std::string& pitch = nameOf(keys, &InitialState::pitch_rad);
  if (p.alpha_limit_enabled && std::abs(relative_rad) >= p.alpha_limit_rad) {
    const std::string limit = pathOf(alphaLimitKeys(), &PayloadParams::alpha_limit_rad);
    const std::string message =
        "expected |" + initial.keyPath(alpha) + " + " + initial.keyPath(pitch) + "| < " + limit +
        " (" + numberText(p.alpha_limit_rad) + " rad; the rod would start beyond its stop), got " +
        numberText(i.alpha_rad) + " + " + numberText(i.pitch_rad) + " = " +
        numberText(relative_rad) + " rad";
    if (initial.has(alpha)) initial.fail(alpha, message);
    if (initial.has(pitch)) initial.fail(pitch, message);
    root.section(payloadKeys().path)
        .section(sectionName(alphaLimitKeys().path))
        .fail(nameOf(alphaLimitKeys(), &PayloadParams::alpha_limit_rad), message);
  }
  checkLoadDistance(initial, setup);
  if (p.kind == PayloadKind::Rod && !p.beta_enabled) {
    for (double InitialState::*member : {&InitialState::beta_rad, &InitialState::beta_rate_rad_s}) {
      const std::string& key = nameOf(keys, member);
      if (i.*member != 0.0) {
        initial.fail(
            key, "expected 0 while " + pathOf(payloadKeys(), &PayloadParams::beta_enabled) +
                     " is false (the beta hinge is locked), got \"" + initial.written(key) + "\"");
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
  sc.name = fs::path(file).stem().string();
  for (const ScenarioSection& section : scenarioSections()) section.read(root, sc);
  root.finish();
  // Cross-field checks the individual keys cannot make.
  checkRunLength(root, sc.setup.sim);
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
  return nameOf(kReferenceKindNames, kind);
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
    case ReferenceSpec::Kind::Waypoints:
      return std::make_shared<WaypointReference>(r.waypoints);
  }
  return nullptr;
}

}  // namespace slungsim
