#include "render/FlightLog.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/TelemetryReader.hpp"

namespace slungsim {

namespace {

using Json = nlohmann::json;

void readRotorPositions(const Json& scene, const std::string& file, SceneInfo& out);
void readPayloadAndGround(const Json& summary, const std::string& file, SceneInfo& out);

const Json& key(const Json& j, const std::string& path, const std::string& name,
                const std::string& file) {
  if (!j.is_object() || !j.contains(name)) {
    throw FlightLogError(file + ": missing key '" + path + name +
                         "' (summary.json written by an older slungsim? run the scenario again)");
  }
  return j.at(name);
}

double number(const Json& j, const std::string& path, const std::string& name,
              const std::string& file) {
  const Json& v = key(j, path, name, file);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw FlightLogError(file + ": key '" + path + name + "': expected a finite number, got " +
                         v.dump());
  }
  return v.get<double>();
}

std::string text(const Json& j, const std::string& name, const std::string& file) {
  const Json& v = key(j, "", name, file);
  if (!v.is_string()) throw FlightLogError(file + ": key '" + name + "': expected a string");
  return v.get<std::string>();
}

/// The columns a sample is built from, by index (the reader has checked that the header is the
/// column table of the summary's payload, so every one is there).
struct Columns {
  std::size_t t, x, y, z, vx, vy, vz, roll, pitch, yaw, p, q, r, alpha, alpha_dot, beta, beta_dot,
      thrust, f[4], x_ref, y_ref, z_ref, vx_ref, vy_ref, vz_ref, mass_x, mass_y, mass_z, wind_x,
      wind_y, wind_z;
  std::vector<std::array<std::size_t, 3>> links;  ///< chain: link<i>_x/_y/_z, i = 1..N
  std::optional<std::size_t> tension, cable_distance;

  Columns(const TelemetryReader& rows, const SceneInfo& scene) {
    auto need = [&](const std::string& name) {
      if (const auto i = rows.find(name)) return *i;
      throw FlightLogError(rows.path() + ": missing column '" + name + "'");
    };
    t = need("t");
    x = need("x");
    y = need("y");
    z = need("z");
    vx = need("vx");
    vy = need("vy");
    vz = need("vz");
    roll = need("roll");
    pitch = need("pitch");
    yaw = need("yaw");
    p = need("p");
    q = need("q");
    r = need("r");
    alpha = need("alpha");
    alpha_dot = need("alpha_dot");
    beta = need("beta");
    beta_dot = need("beta_dot");
    thrust = need("thrust");
    const char* names[4] = {"f1", "f2", "f3", "f4"};
    for (int i = 0; i < 4; ++i) f[i] = need(names[i]);
    x_ref = need("x_ref");
    y_ref = need("y_ref");
    z_ref = need("z_ref");
    vx_ref = need("vx_ref");
    vy_ref = need("vy_ref");
    vz_ref = need("vz_ref");
    mass_x = need("mass_x");
    mass_y = need("mass_y");
    mass_z = need("mass_z");
    wind_x = need("wind_x");
    wind_y = need("wind_y");
    wind_z = need("wind_z");
    if (scene.payload_kind == PayloadKind::Chain) {
      for (int i = 1; i <= scene.payload_links; ++i) {
        const std::string link = "link" + std::to_string(i);
        links.push_back({need(link + "_x"), need(link + "_y"), need(link + "_z")});
      }
    }
    if (scene.payload_kind == PayloadKind::Cable) {
      tension = need("tension");
      cable_distance = need("cable_distance");
    }
  }

  Eigen::Vector3d link(const std::vector<double>& v, std::size_t i) const {
    return {v[links[i][0]], v[links[i][1]], v[links[i][2]]};
  }
};

}  // namespace

FlightLog::FlightLog(const std::string& run_dir)
    : dir_(run_dir),
      summary_path_((std::filesystem::path(run_dir) / "summary.json").string()),
      telemetry_path_((std::filesystem::path(run_dir) / "telemetry.csv").string()) {
  if (!std::filesystem::is_directory(run_dir)) {
    throw FlightLogError("render --from " + run_dir + ": no such folder");
  }
  try {
    readSummary();
    facts_ = readRunFacts(summary_path_);
    scanTelemetry();
  } catch (const TelemetryFileError& e) {
    throw FlightLogError(e.what());
  }
}

void FlightLog::readSummary() {
  const std::string& file = summary_path_;
  Json j;
  try {
    j = Json::parse(readRegularFile(file, kMaxSummaryBytes));  // not a FIFO, device or folder
  } catch (const Json::exception& e) {
    throw FlightLogError(file + ": not valid JSON (" + e.what() + ")");
  }
  scene_.scenario_name = text(j, "scenario", file);
  status_ = text(j, "status", file);
  log_rate_hz_ = number(key(j, "", "rates", file), "rates.", "log_hz", file);
  if (!(log_rate_hz_ > 0.0)) throw FlightLogError(file + ": key 'rates.log_hz': expected > 0");
  duration_s_ = number(j, "", "duration_requested_s", file);
  const Json& s = key(j, "", "scene", file);
  scene_.rod_length_m = number(s, "scene.", "rod_length_m", file);
  scene_.arm_length_m = number(s, "scene.", "arm_length_m", file);
  scene_.hinge_offset_m = number(s, "scene.", "hinge_offset_m", file);
  scene_.mass_radius_m = number(s, "scene.", "bob_radius_m", file);
  scene_.reference_yaw_rad = number(s, "scene.", "reference_yaw_rad", file);
  thrust_coefficient_N_s2_ = number(s, "scene.", "thrust_coefficient_N_s2", file);
  const Json& spins = key(s, "scene.", "rotor_spin_directions", file);
  if (!spins.is_array() || spins.size() != 4) {
    throw FlightLogError(file + ": key 'scene.rotor_spin_directions': expected 4 numbers");
  }
  for (int i = 0; i < 4; ++i) spin_[i] = spins[i].is_number() ? spins[i].get<int>() : 0;
  readRotorPositions(s, file, scene_);
  const Json& label = key(s, "scene.", "controller_label", file);
  scene_.controller_name = label.is_string() ? label.get<std::string>() : "";
  if (!(scene_.rod_length_m > 0.0) || !(scene_.arm_length_m > 0.0)) {
    throw FlightLogError(file + ": keys 'scene.rod_length_m' and 'scene.arm_length_m' must be > 0");
  }
  readPayloadAndGround(j, file, scene_);
}

namespace {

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
    const std::string kind = k.is_string() ? k.get<std::string>() : "";
    if (kind != "rod" && kind != "chain" && kind != "cable") {
      throw FlightLogError(file + ": key 'scene.payload_kind': expected \"rod\", \"chain\" or " +
                           "\"cable\", got " + k.dump());
    }
    out.payload_kind = kind == "chain"   ? PayloadKind::Chain
                       : kind == "cable" ? PayloadKind::Cable
                                         : PayloadKind::Rod;
  }
  const bool chain = out.payload_kind == PayloadKind::Chain;
  if (chain || s.contains("payload_links")) {
    const double n = number(s, "scene.", "payload_links", file);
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
    out.cable_length_m = number(s, "scene.", "cable_length_m", file);
    if (!(out.cable_length_m > 0.0)) {
      throw FlightLogError(file + ": key 'scene.cable_length_m': expected > 0");
    }
  }
  if (s.contains("payload_length_m")) {
    out.rod_length_m = number(s, "scene.", "payload_length_m", file);
    if (!(out.rod_length_m > 0.0)) {
      throw FlightLogError(file + ": key 'scene.payload_length_m': expected > 0");
    }
  }
  if (s.contains("ground_height_m")) {
    out.ground_enabled = true;
    out.ground_height_m = number(s, "scene.", "ground_height_m", file);
  } else if (summary.contains("ground")) {  // written before scene.ground_height_m
    out.ground_enabled = true;
    out.ground_height_m = number(summary["ground"], "ground.", "height_m", file);
  }
  out.load_contact_radius_m = out.mass_radius_m > 0.0 ? out.mass_radius_m : 0.01;
  if (s.contains("vehicle_contact_radius_m")) {
    out.vehicle_contact_radius_m = number(s, "scene.", "vehicle_contact_radius_m", file);
  }
  if (s.contains("load_contact_radius_m")) {
    out.load_contact_radius_m = number(s, "scene.", "load_contact_radius_m", file);
  }
}

}  // namespace

void FlightLog::scanTelemetry() {
  TelemetryReader rows(telemetry_path_, facts_);
  const Columns c(rows, scene_);
  std::vector<double> v;
  // The reference path at the live renderer's times: n + 1 points over the requested duration.
  const int n = static_cast<int>(std::clamp(duration_s_ * 20.0, 2.0, 4000.0));
  int next_point = 0;
  std::vector<double> prev;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  while (rows.next(v)) {      // to the end: the reader checks every row and the summary's time
    if (!rows.rowFinite()) {  // a diverged run's NaN/Inf tail: rendered up to it
      if (non_finite_rows_++ == 0) non_finite_from_s_ = v[c.t];
      continue;
    }
    const Eigen::Vector3d ref(v[c.x_ref], v[c.y_ref], v[c.z_ref]);
    while (next_point <= n && duration_s_ * next_point / n <= v[c.t] + 1e-12) {
      const double t = duration_s_ * next_point / n;
      Eigen::Vector3d p = ref;
      if (!prev.empty() && v[c.t] > prev[c.t]) {
        const double w = std::clamp((t - prev[c.t]) / (v[c.t] - prev[c.t]), 0.0, 1.0);
        p = (1.0 - w) * Eigen::Vector3d(prev[c.x_ref], prev[c.y_ref], prev[c.z_ref]) + w * ref;
      }
      scene_.reference_path_W.push_back(p);
      ++next_point;
    }
    auto include = [&](const Eigen::Vector3d& q) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    };
    include(Eigen::Vector3d(v[c.x], v[c.y], v[c.z]));
    include(Eigen::Vector3d(v[c.mass_x], v[c.mass_y], v[c.mass_z]));
    for (std::size_t i = 0; i < c.links.size(); ++i) include(c.link(v, i));
    prev = v;
    ++rows_;
  }
  if (rows_ == 0) {
    throw FlightLogError(telemetry_path_ +
                         ": no finite row to render (the run diverged at its first row)");
  }
  scene_.has_flight_extent = true;
  scene_.flight_lo_W = lo;
  scene_.flight_hi_W = hi;
}

namespace {

/// A link from `top` to `end` (positions only: telemetry has no link velocities).
LinkKinematics linkBetween(const Eigen::Vector3d& top, const Eigen::Vector3d& end) {
  LinkKinematics k;
  const Eigen::Vector3d d = end - top;
  k.p_top_W = top;
  k.p_end_W = end;
  k.p_mid_W = top + 0.5 * d;
  k.length_m = d.norm();
  if (k.length_m > 1e-12) k.dir_W = d / k.length_m;
  return k;
}

/// The sample's links from the row: a chain's from its link columns, else hinge to load.
void setLinks(const std::vector<double>& v, const Columns& c, const SceneInfo& scene,
              BodyKinematics& b) {
  if (c.links.empty()) {  // rod or cable: one link from the hinge to the load
    b.links.assign(1, linkBetween(b.vehicles.front().p_attachment_W, b.p_mass_W));
    if (scene.payload_kind == PayloadKind::Rod) b.links[0].length_m = scene.rod_length_m;
    return;
  }
  b.links.clear();
  Eigen::Vector3d top = b.vehicles.front().p_attachment_W;
  for (std::size_t i = 0; i < c.links.size(); ++i) {
    b.links.push_back(linkBetween(top, c.link(v, i)));
    top = b.links.back().p_end_W;
  }
}

}  // namespace

void FlightLog::forEachSample(const std::function<bool(std::int64_t, const SimSample&)>& f) const {
  TelemetryReader rows(telemetry_path_, facts_);
  const Columns c(rows, scene_);
  std::vector<double> v;
  for (std::int64_t i = 0; i < rows_ && rows.next(v); ++i) {  // the finite rows
    SimSample s;
    s.tick = i;
    s.t_s = v[c.t];
    BodyKinematics& b = s.body;
    b.vehicles.front().p_W = {v[c.x], v[c.y], v[c.z]};
    b.vehicles.front().v_W = {v[c.vx], v[c.vy], v[c.vz]};
    s.vehicles.front().roll_rad = v[c.roll];
    s.vehicles.front().pitch_rad = v[c.pitch];
    s.vehicles.front().yaw_rad = v[c.yaw];
    s.vehicles.front().q_WB =
        Eigen::AngleAxisd(s.vehicles.front().yaw_rad, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(s.vehicles.front().pitch_rad, Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(s.vehicles.front().roll_rad, Eigen::Vector3d::UnitX());
    b.vehicles.front().R_WB = s.vehicles.front().q_WB.toRotationMatrix();
    b.vehicles.front().w_B = {v[c.p], v[c.q], v[c.r]};
    b.vehicles.front().p_attachment_W =
        b.vehicles.front().p_W +
        b.vehicles.front().R_WB * Eigen::Vector3d(0, 0, -scene_.hinge_offset_m);
    b.p_mass_W = {v[c.mass_x], v[c.mass_y], v[c.mass_z]};
    setLinks(v, c, scene_, b);
    if (c.tension) s.vehicles.front().line_tension_N = v[*c.tension];
    if (c.cable_distance) b.links[0].length_m = v[*c.cable_distance];
    s.vehicles.front().alpha_rad = v[c.alpha];
    s.vehicles.front().beta_rad = v[c.beta];
    s.vehicles.front().alpha_rate_rad_s = v[c.alpha_dot];
    s.vehicles.front().beta_rate_rad_s = v[c.beta_dot];
    s.vehicles.front().command.thrust_N = v[c.thrust];
    const double kf = thrust_coefficient_N_s2_;
    for (int k = 0; k < 4; ++k) {
      const double force = v[c.f[k]];
      s.vehicles.front().rotor_thrust_N[k] = force;
      s.vehicles.front().rotor_speed_rad_s[k] =
          spin_[k] * (kf > 0 ? std::sqrt(std::max(0.0, force) / kf) : 0.0);
    }
    s.vehicles.front().reference.p_W = {v[c.x_ref], v[c.y_ref], v[c.z_ref]};
    s.vehicles.front().reference.v_W = {v[c.vx_ref], v[c.vy_ref], v[c.vz_ref]};
    s.vehicles.front().reference.yaw_rad = scene_.reference_yaw_rad;
    s.aero.vehicles.front().wind_W = {v[c.wind_x], v[c.wind_y], v[c.wind_z]};
    if (!f(i, s)) return;
  }
}

}  // namespace slungsim
