#include "render/FlightLog.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/TelemetryReader.hpp"
#include "engine/TelemetrySchema.hpp"

namespace slungsim {

namespace {

using Json = nlohmann::ordered_json;

std::string text(const Json& j, const std::string& name, const std::string& file) {
  const Json& v = summaryKey(j, "", name, file);
  if (!v.is_string()) throw FlightLogError(file + ": key '" + name + "': expected a string");
  return v.get<std::string>();
}

/// A column name, checked against the schema at compile time (engine/TelemetrySchema.hpp).
consteval std::string_view col(std::string_view name) {
  return telemetryColumnName(name);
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
    auto need = [&](std::string_view view) {
      const std::string name(view);
      if (const auto i = rows.find(name)) return *i;
      throw FlightLogError(rows.path() + ": missing column '" + name + "'");
    };
    t = need(col("t"));
    x = need(col("x"));
    y = need(col("y"));
    z = need(col("z"));
    vx = need(col("vx"));
    vy = need(col("vy"));
    vz = need(col("vz"));
    roll = need(col("roll"));
    pitch = need(col("pitch"));
    yaw = need(col("yaw"));
    p = need(col("p"));
    q = need(col("q"));
    r = need(col("r"));
    alpha = need(col("alpha"));
    alpha_dot = need(col("alpha_dot"));
    beta = need(col("beta"));
    beta_dot = need(col("beta_dot"));
    thrust = need(col("thrust"));
    constexpr std::string_view names[4] = {col("f1"), col("f2"), col("f3"), col("f4")};
    for (int i = 0; i < 4; ++i) f[i] = need(names[i]);
    x_ref = need(col("x_ref"));
    y_ref = need(col("y_ref"));
    z_ref = need(col("z_ref"));
    vx_ref = need(col("vx_ref"));
    vy_ref = need(col("vy_ref"));
    vz_ref = need(col("vz_ref"));
    mass_x = need(col("mass_x"));
    mass_y = need(col("mass_y"));
    mass_z = need(col("mass_z"));
    wind_x = need(col("wind_x"));
    wind_y = need(col("wind_y"));
    wind_z = need(col("wind_z"));
    if (scene.payload_kind == PayloadKind::Chain) {
      for (int i = 1; i <= scene.payload_links; ++i) {
        links.push_back(
            {need(linkColumnName(i, 0)), need(linkColumnName(i, 1)), need(linkColumnName(i, 2))});
      }
    }
    if (scene.payload_kind == PayloadKind::Cable) {
      tension = need(col("tension"));
      cable_distance = need(col("cable_distance"));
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
  (void)text(j, "scenario", file);  // named first when missing, as before the scene is read
  status_ = text(j, "status", file);
  log_rate_hz_ = summaryNumber(summaryKey(j, "", "rates", file), "rates.", "log_hz", file);
  if (!(log_rate_hz_ > 0.0)) throw FlightLogError(file + ": key 'rates.log_hz': expected > 0");
  duration_s_ = summaryNumber(j, "", "duration_requested_s", file);
  SceneBlock block = sceneFromSummary(j, file);  // render/SceneBlock.hpp: the one builder
  scene_ = std::move(block.scene);
  thrust_coefficient_N_s2_ = block.thrust_coefficient_N_s2;
  spin_ = block.spin;
}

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
