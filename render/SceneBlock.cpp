#include "render/SceneBlock.hpp"

#include <algorithm>
#include <cmath>

namespace slungsim {

namespace {

using Json = nlohmann::ordered_json;

/// scene.rotor_positions_B_m, or the "+" layout of scene.arm_length_m for a summary written
/// before rotor layouts were data.
void readRotorPositions(const Json& scene, const std::string& file, SceneInfo& out) {
  const double d = out.arm_length_m;
  out.rotor_positions_B_m = {Eigen::Vector3d(0, d, 0), Eigen::Vector3d(0, -d, 0),
                             Eigen::Vector3d(-d, 0, 0), Eigen::Vector3d(d, 0, 0)};
  if (!scene.contains("rotor_positions_B_m")) return;  // a summary from before rotor layouts
  const Json& hubs = scene["rotor_positions_B_m"];
  auto vector3 = [](const Json& v) {
    return v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() &&
           v[2].is_number();
  };
  if (!hubs.is_array() || hubs.size() != 4 || !std::all_of(hubs.begin(), hubs.end(), vector3)) {
    throw FlightLogError(file +
                         ": key 'scene.rotor_positions_B_m': expected 4 positions [x, y, z] [m]");
  }
  for (int i = 0; i < 4; ++i) {
    out.rotor_positions_B_m[i] = {hubs[i][0].get<double>(), hubs[i][1].get<double>(),
                                  hubs[i][2].get<double>()};
  }
}

/// scene.payload_kind, payload_links, payload_length_m, cable_length_m and the ground
/// (scene.ground_height_m, or the "ground" block of a summary from before it) with its contact
/// radii. A summary without payload_kind is from before payloads were data: a rod.
void readPayloadAndGround(const Json& summary, const std::string& file, SceneInfo& out) {
  const Json& s = summary.at("scene");
  if (s.contains("payload_kind")) {
    const Json& k = s["payload_kind"];
    const std::optional<PayloadKind> kind =
        payloadKindNamed(k.is_string() ? k.get<std::string>() : "");
    if (!kind) {
      throw FlightLogError(file + ": key 'scene.payload_kind': expected " +
                           quotedNames(kPayloadKindNames) + ", got " + k.dump());
    }
    out.payload_kind = *kind;
  }
  const bool chain = out.payload_kind == PayloadKind::Chain;
  if (chain || s.contains("payload_links")) {
    const double n = summaryNumber(s, "scene.", "payload_links", file);
    if (!(n >= 1.0 && n <= 100000.0 && n == std::floor(n)) || (!chain && n != 1.0)) {
      throw FlightLogError(file + ": key 'scene.payload_links': expected " +
                           (chain
                                ? "a whole number >= 1"
                                : "1 for kind " + std::string(payloadKindName(out.payload_kind))) +
                           ", got " + s["payload_links"].dump());
    }
    out.payload_links = static_cast<int>(n);
  }
  if (out.payload_kind == PayloadKind::Cable) {
    out.cable_length_m = summaryNumber(s, "scene.", "cable_length_m", file);
    if (!(out.cable_length_m > 0.0)) {
      throw FlightLogError(file + ": key 'scene.cable_length_m': expected > 0");
    }
  }
  if (s.contains("payload_length_m")) {
    out.rod_length_m = summaryNumber(s, "scene.", "payload_length_m", file);
    if (!(out.rod_length_m > 0.0)) {
      throw FlightLogError(file + ": key 'scene.payload_length_m': expected > 0");
    }
  }
  if (s.contains("ground_height_m")) {
    out.ground_enabled = true;
    out.ground_height_m = summaryNumber(s, "scene.", "ground_height_m", file);
  } else if (summary.contains("ground")) {  // written before scene.ground_height_m
    out.ground_enabled = true;
    out.ground_height_m = summaryNumber(summary["ground"], "ground.", "height_m", file);
  }
  out.load_contact_radius_m = out.mass_radius_m > 0.0 ? out.mass_radius_m : 0.01;
  if (s.contains("vehicle_contact_radius_m")) {
    out.vehicle_contact_radius_m = summaryNumber(s, "scene.", "vehicle_contact_radius_m", file);
  }
  if (s.contains("load_contact_radius_m")) {
    out.load_contact_radius_m = summaryNumber(s, "scene.", "load_contact_radius_m", file);
  }
}

}  // namespace

const nlohmann::ordered_json& summaryKey(const nlohmann::ordered_json& j, const std::string& path,
                                         const std::string& name, const std::string& file) {
  if (!j.is_object() || !j.contains(name)) {
    throw FlightLogError(file + ": missing key '" + path + name +
                         "' (summary.json written by an older slungsim? run the scenario again)");
  }
  return j.at(name);
}

double summaryNumber(const nlohmann::ordered_json& j, const std::string& path,
                     const std::string& name, const std::string& file) {
  const nlohmann::ordered_json& v = summaryKey(j, path, name, file);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw FlightLogError(file + ": key '" + path + name + "': expected a finite number, got " +
                         v.dump());
  }
  return v.get<double>();
}

SceneBlock sceneFromSummary(const nlohmann::ordered_json& summary, const std::string& file) {
  SceneBlock block;
  SceneInfo& scene = block.scene;
  const Json& name = summaryKey(summary, "", "scenario", file);
  if (!name.is_string()) throw FlightLogError(file + ": key 'scenario': expected a string");
  scene.scenario_name = name.get<std::string>();
  const Json& s = summaryKey(summary, "", "scene", file);
  scene.rod_length_m = summaryNumber(s, "scene.", "rod_length_m", file);
  scene.arm_length_m = summaryNumber(s, "scene.", "arm_length_m", file);
  scene.hinge_offset_m = summaryNumber(s, "scene.", "hinge_offset_m", file);
  scene.mass_radius_m = summaryNumber(s, "scene.", "bob_radius_m", file);
  scene.reference_yaw_rad = summaryNumber(s, "scene.", "reference_yaw_rad", file);
  block.thrust_coefficient_N_s2 = summaryNumber(s, "scene.", "thrust_coefficient_N_s2", file);
  const Json& spins = summaryKey(s, "scene.", "rotor_spin_directions", file);
  if (!spins.is_array() || spins.size() != 4) {
    throw FlightLogError(file + ": key 'scene.rotor_spin_directions': expected 4 numbers");
  }
  for (int i = 0; i < 4; ++i) block.spin[i] = spins[i].is_number() ? spins[i].get<int>() : 0;
  readRotorPositions(s, file, scene);
  const Json& label = summaryKey(s, "scene.", "controller_label", file);
  scene.controller_name = label.is_string() ? label.get<std::string>() : "";
  if (!(scene.rod_length_m > 0.0) || !(scene.arm_length_m > 0.0)) {
    throw FlightLogError(file + ": keys 'scene.rod_length_m' and 'scene.arm_length_m' must be > 0");
  }
  readPayloadAndGround(summary, file, scene);
  return block;
}

}  // namespace slungsim
