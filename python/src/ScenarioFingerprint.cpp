#include "python/src/ScenarioFingerprint.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string_view>

namespace slungsim::python {
namespace {

// Each parameter struct is written field by field below. A field added to one of these structs
// must be added here too, or states of scenarios that differ only in it would pass for each
// other: on the one ABI the project builds for, the structs' sizes are pinned so that the
// compiler points here when one grows.
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(RotorArm) == 48, "a RotorArm field: add it to writeVehicle");
static_assert(sizeof(RotorParams) == 232, "a RotorParams field: add it to writeVehicle");
static_assert(sizeof(RotorFault) == 24, "a RotorFault field: add it to writeVehicle");
static_assert(sizeof(VehicleParams) == 296, "a VehicleParams field: add it to writeVehicle");
static_assert(sizeof(ChainLink) == 24, "a ChainLink field: add it to writePayload");
static_assert(sizeof(CableParams) == 24, "a CableParams field: add it to writePayload");
static_assert(sizeof(PayloadParams) == 128, "a PayloadParams field: add it to writePayload");
static_assert(sizeof(RateParams) == 16, "a RateParams field: add it to writeRun");
static_assert(sizeof(InputNoiseParams) == 16, "an InputNoiseParams field: add it to writeRun");
static_assert(sizeof(DivergenceLimits) == 40, "a DivergenceLimits field: add it to writeRun");
static_assert(sizeof(GroundParams) == 32, "a GroundParams field: add it to writeRun");
static_assert(sizeof(SimulationParams) == 128, "a SimulationParams field: add it to writeRun");
static_assert(sizeof(InitialState) == 136, "an InitialState field: add it to writeInitial");
static_assert(sizeof(SensorParams) == 72, "a SensorParams field: add it to writeSensors");
static_assert(sizeof(MeanWindParams) == 40, "a MeanWindParams field: add it to writeAero");
static_assert(sizeof(GustParams) == 64, "a GustParams field: add it to writeAero");
static_assert(sizeof(DrydenParams) == 80, "a DrydenParams field: add it to writeAero");
static_assert(sizeof(ShearParams) == 32, "a ShearParams field: add it to writeAero");
static_assert(sizeof(DragParams) == 88, "a DragParams field: add it to writeAero");
static_assert(sizeof(WindParams) == 176, "a WindParams member: add it to writeAero");
static_assert(sizeof(AeroParams) == 264, "an AeroParams member: add it to writeAero");
static_assert(sizeof(VehicleSetup) == 432, "a VehicleSetup member: add it here");
static_assert(sizeof(SimulationSetup) == 616, "a SimulationSetup member: add it here");
static_assert(sizeof(Waypoint) == 40, "a Waypoint field: add it to writeReference");
static_assert(sizeof(ReferenceSpec) == 160, "a ReferenceSpec field: add it to writeReference");
static_assert(sizeof(ControllerChoice) == 112,
              "a ControllerChoice field: add it to writeController");
#endif

/// The lines under construction, with a key prefix ("payload.").
class Lines {
 public:
  explicit Lines(ScenarioFingerprint& out) : out_(out) {}

  void text(const std::string& key, std::string value) {
    out_.parameters.emplace_back(prefix_ + key, std::move(value));
  }
  void number(const std::string& key, double v) { text(key, shortest(v)); }
  void integer(const std::string& key, std::int64_t v) { text(key, std::to_string(v)); }
  void flag(const std::string& key, bool v) { text(key, v ? "true" : "false"); }
  void vector(const std::string& key, const Eigen::Vector3d& v) {
    std::string value = "[";
    value += shortest(v.x());
    value += ", ";
    value += shortest(v.y());
    value += ", ";
    value += shortest(v.z());
    value += "]";
    text(key, std::move(value));
  }
  void setPrefix(std::string prefix) { prefix_ = std::move(prefix); }

 private:
  static std::string shortest(double v) {
    std::array<char, 32> buffer{};
    const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v).ptr;
    return std::string(buffer.data(), end);
  }

  ScenarioFingerprint& out_;
  std::string prefix_;
};

void writeVehicle(const VehicleParams& v, Lines& l) {
  l.setPrefix("vehicle.");
  l.number("mass_kg", v.mass_kg);
  l.vector("inertia_kgm2", v.inertia_B_kgm2);
  l.number("collision_radius_m", v.collision_radius_m);
  const RotorParams& r = v.rotors;
  l.number("rotors.arm_length_m", r.arm_length_m);
  for (std::size_t i = 0; i < r.arms.size(); ++i) {
    const std::string arm = "rotors.arms[" + std::to_string(i) + "].";
    l.number(arm + "angle_rad", r.arms[i].angle_rad);
    l.number(arm + "length_m", r.arms[i].length_m);
    l.integer(arm + "spin", r.arms[i].spin);
    l.vector(arm + "thrust_axis", r.arms[i].thrust_axis_B);
  }
  l.number("rotors.max_thrust_N", r.max_thrust_N);
  l.number("rotors.motor_time_constant_s", r.motor_time_constant_s);
  l.number("rotors.yaw_moment_per_thrust_m", r.yaw_moment_per_thrust_m);
  l.number("rotors.thrust_coefficient_N_s2", r.thrust_coefficient_N_s2);
  l.integer("faults.count", static_cast<std::int64_t>(v.faults.size()));
  for (std::size_t i = 0; i < v.faults.size(); ++i) {
    const std::string fault = "faults[" + std::to_string(i) + "].";
    l.integer(fault + "rotor", v.faults[i].rotor);
    l.number(fault + "at_s", v.faults[i].at_s);
    l.number(fault + "thrust_fraction", v.faults[i].thrust_fraction);
  }
}

void writePayload(const PayloadParams& p, Lines& l) {
  l.setPrefix("payload.");
  l.text("kind", payloadKindName(p.kind));
  l.number("mass_kg", p.mass_kg);
  l.number("rod_length_m", p.rod_length_m);
  l.number("rod_mass_kg", p.rod_mass_kg);
  l.number("bob_radius_m", p.bob_radius_m);
  l.number("hinge_offset_m", p.hinge_offset_m);
  l.flag("alpha_limit.enabled", p.alpha_limit_enabled);
  l.number("alpha_limit.angle_rad", p.alpha_limit_rad);
  l.flag("alpha_limit.fatal", p.alpha_limit_fatal);
  l.flag("beta_enabled", p.beta_enabled);
  l.number("bearing_friction_Nm_s", p.bearing_friction_Nm_s);
  l.integer("chain.links", static_cast<std::int64_t>(p.chain.size()));
  for (std::size_t i = 0; i < p.chain.size(); ++i) {
    const std::string link = "chain[" + std::to_string(i) + "].";
    l.number(link + "length_m", p.chain[i].length_m);
    l.number(link + "mass_kg", p.chain[i].end_mass_kg);
    l.number(link + "line_mass_kg", p.chain[i].line_mass_kg);
  }
  l.number("cable.length_m", p.cable.length_m);
  l.number("cable.elastic.stiffness_EA_N", p.cable.stiffness_EA_N);
  l.number("cable.elastic.damping_ratio", p.cable.damping_ratio);
}

/// The run-wide settings but the seed (see the header).
void writeRun(const SimulationParams& s, Lines& l) {
  l.setPrefix("");
  l.number("duration_s", s.duration_s);
  l.number("gravity_m_s2", s.gravity_m_s2);
  l.number("rates.physics_hz", s.rates.physics_rate_hz);
  l.integer("rates.control_period_ticks", s.rates.control_period_ticks);
  l.integer("rates.log_period_ticks", s.rates.log_period_ticks);
  l.number("input_noise.thrust_variance_N2", s.input_noise.thrust_variance_N2);
  l.number("input_noise.torque_variance_Nm2", s.input_noise.torque_variance_Nm2);
  l.number("limits.max_distance_m", s.limits.max_distance_m);
  l.number("limits.max_speed_m_s", s.limits.max_speed_m_s);
  l.number("limits.max_body_rate_rad_s", s.limits.max_body_rate_rad_s);
  l.number("limits.max_touchdown_speed_m_s", s.limits.max_touchdown_speed_m_s);
  l.number("limits.max_load_touchdown_speed_m_s", s.limits.max_load_touchdown_speed_m_s);
  l.flag("ground.enabled", s.ground.enabled);
  l.number("ground.height_m", s.ground.height_m);
  l.number("ground.friction", s.ground.friction);
  l.number("ground.restitution", s.ground.restitution);
}

void writeInitial(const InitialState& i, Lines& l) {
  l.setPrefix("initial.");
  l.vector("position_m", i.p_W_m);
  l.vector("velocity_m_s", i.v_W_m_s);
  l.number("roll_rad", i.roll_rad);
  l.number("pitch_rad", i.pitch_rad);
  l.number("yaw_rad", i.yaw_rad);
  l.vector("body_rate_rad_s", i.w_B_rad_s);
  l.number("alpha_rad", i.alpha_rad);
  l.number("alpha_rate_rad_s", i.alpha_rate_rad_s);
  l.number("beta_rad", i.beta_rad);
  l.number("beta_rate_rad_s", i.beta_rate_rad_s);
  l.number("load_distance_m", i.load_distance_m);
}

void writeSensors(const SensorParams& s, Lines& l) {
  l.setPrefix("sensors.");
  l.number("alpha_noise_rad", s.alpha_noise_rad);
  l.number("alpha_bias_rad", s.alpha_bias_rad);
  l.number("alpha_rate_noise_rad_s", s.alpha_rate_noise_rad_s);
  l.number("alpha_rate_bias_rad_s", s.alpha_rate_bias_rad_s);
  l.number("position_noise_m", s.position_noise_m);
  l.number("velocity_noise_m_s", s.velocity_noise_m_s);
  l.number("attitude_noise_rad", s.attitude_noise_rad);
  l.number("body_rate_noise_rad_s", s.body_rate_noise_rad_s);
  l.integer("latency_control_periods", s.latency_control_periods);
  l.integer("jitter_max_ticks", s.jitter_max_ticks);
}

void writeAero(const AeroParams& a, Lines& l) {
  l.setPrefix("wind.");
  const WindParams& w = a.wind;
  l.vector("mean.velocity_m_s", w.mean.velocity_W_m_s);
  l.number("mean.speed_m_s", w.mean.speed_m_s);
  l.number("mean.from_azimuth_deg", w.mean.from_azimuth_deg);
  l.integer("gusts.count", static_cast<std::int64_t>(w.gusts.size()));
  for (std::size_t i = 0; i < w.gusts.size(); ++i) {
    const GustParams& g = w.gusts[i];
    const std::string gust = "gusts[" + std::to_string(i) + "].";
    l.text(gust + "shape", std::string(toString(g.shape)));
    l.number(gust + "onset_s", g.onset_s);
    l.number(gust + "duration_s", g.duration_s);
    l.number(gust + "length_m", g.length_m);
    l.number(gust + "reference_airspeed_m_s", g.reference_airspeed_m_s);
    l.vector(gust + "amplitude_m_s", g.amplitude_W_m_s);
  }
  const DrydenParams& t = w.turbulence;
  l.number("turbulence.wind20ft_m_s", t.wind20ft_m_s);
  l.number("turbulence.altitude_m", t.altitude_m);
  l.vector("turbulence.sigma_m_s", t.sigma_m_s);
  l.vector("turbulence.scale_length_m", t.scale_length_m);
  l.number("turbulence.airspeed_m_s", t.airspeed_m_s);
  l.number("turbulence.min_airspeed_m_s", t.min_airspeed_m_s);
  l.text("shear.kind", std::string(toString(w.shear.kind)));
  l.number("shear.exponent", w.shear.exponent);
  l.number("shear.reference_height_m", w.shear.reference_height_m);
  l.number("shear.roughness_length_m", w.shear.roughness_length_m);
  l.setPrefix("drag.");
  const DragParams& d = a.drag;
  l.number("air_density_kg_m3", d.air_density_kg_m3);
  l.vector("vehicle_cd_area_m2", d.vehicle_cd_area_B_m2);
  l.number("mass_cd", d.mass_cd);
  l.number("mass_diameter_m", d.mass_diameter_m);
  l.number("rod_cd", d.rod_cd);
  l.number("rod_diameter_m", d.rod_diameter_m);
  l.vector("rotor_drag_N_s_m", d.rotor_drag_coefficients_B_N_s_m);
}

/// Every kind's fields, whatever the kind (the loader accepts them all, see worlds/README.md).
void writeReference(const ReferenceSpec& r, Lines& l) {
  l.setPrefix("reference.");
  l.text("kind", std::string(toString(r.kind)));
  l.vector("position_m", r.position_W_m);
  l.number("yaw_rad", r.yaw_rad);
  l.vector("velocity_m_s", r.velocity_W_m_s);
  l.number("start_s", r.start_s);
  l.number("duration_s", r.duration_s);
  l.vector("direction", r.direction_W);
  l.number("v_max_m_s", r.v_max_m_s);
  l.number("ramp_s", r.ramp_s);
  l.number("hold_s", r.hold_s);
  l.integer("cycles", r.cycles);
  // Nothing without waypoints: the fingerprints of scenarios from before the kind stay the same.
  if (r.waypoints.empty()) return;
  l.integer("waypoints.count", static_cast<std::int64_t>(r.waypoints.size()));
  for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
    const Waypoint& w = r.waypoints[i];
    const std::string waypoint = "waypoints[" + std::to_string(i) + "].";
    l.number(waypoint + "t_s", w.t_s);
    l.vector(waypoint + "position_m", w.position_W_m);
    l.number(waypoint + "yaw_rad", w.yaw_rad);
  }
}

/// A registered law by its name and resolved gains (defaults, preset, explicit values: the same
/// gains reached through a preset or written out are the same law).
void writeController(const ControllerChoice& c, bool python_controller, Lines& l) {
  l.setPrefix("controller.");
  if (python_controller) {
    l.text("name", "python");
    return;
  }
  l.text("name", c.name);
  const ControllerEntry* entry = ControllerRegistry::builtIn().find(c.name);
  const GainValues gains = entry != nullptr ? entry->resolveGains(c.preset, c.gains) : c.gains;
  for (const auto& [name, value] : gains) l.number("gains." + name, value);
}

std::string fnv1a64Hex(const std::vector<std::pair<std::string, std::string>>& parameters) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto add = [&hash](std::string_view text) {
    for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  };
  for (const auto& [key, value] : parameters) {
    add(key);
    add(" = ");
    add(value);
    add("\n");
  }
  std::array<char, 17> hex{};
  std::snprintf(hex.data(), hex.size(), "%016llx", static_cast<unsigned long long>(hash));
  return std::string(hex.data(), 16);
}

}  // namespace

ScenarioFingerprint scenarioFingerprint(const Scenario& scenario, bool python_controller) {
  ScenarioFingerprint out;
  Lines lines(out);
  // One vehicle: its keys as the one-vehicle form spells them (vehicle., initial.).
  writeVehicle(scenario.setup.vehicles.front().params, lines);
  writePayload(scenario.setup.payload, lines);
  writeRun(scenario.setup.sim, lines);
  writeInitial(scenario.setup.vehicles.front().initial, lines);
  writeSensors(scenario.setup.sensors, lines);
  writeAero(scenario.setup.aero, lines);
  writeReference(scenario.reference, lines);
  writeController(scenario.controller, python_controller, lines);
  out.hash = fnv1a64Hex(out.parameters);
  return out;
}

std::string fingerprintDifference(const ScenarioFingerprint& here, const ScenarioFingerprint& state,
                                  std::size_t max_listed) {
  // Both lists are in the same order; a key present in one only (a longer chain, another
  // controller's gains) is reported as absent on the other side.
  std::map<std::string, std::pair<std::string, std::string>> values;
  std::vector<std::string> order;
  for (const auto& [key, value] : here.parameters) {
    if (values.emplace(key, std::pair{value, std::string("(none)")}).second) order.push_back(key);
  }
  for (const auto& [key, value] : state.parameters) {
    auto [it, inserted] = values.emplace(key, std::pair{std::string("(none)"), value});
    if (inserted) {
      order.push_back(key);
    } else {
      it->second.second = value;
    }
  }
  std::string text;
  std::size_t listed = 0, differing = 0;
  for (const std::string& key : order) {
    const auto& [mine, theirs] = values.at(key);
    if (mine == theirs) continue;
    ++differing;
    if (listed == max_listed) continue;
    ++listed;
    if (!text.empty()) text += "; ";
    text += key + ": " + mine + " here, " + theirs + " in the state";
  }
  if (differing > listed) text += "; and " + std::to_string(differing - listed) + " more";
  return text;
}

}  // namespace slungsim::python
