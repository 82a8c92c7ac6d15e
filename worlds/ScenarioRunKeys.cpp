// The key tables of the run: the top-level keys, `rates`, `reference`, `input_noise`,
// `limits`, `sensors` and `ground`.
#include "worlds/ScenarioKeys.hpp"

#include <cmath>
#include <sstream>

#include "worlds/ScenarioKeyRows.hpp"

namespace slungsim {

using namespace scenario_keys;  // the private helpers of Scenario*Keys.cpp

namespace {

/// A rate given in Hz that must be physics_hz divided by a whole number of ticks.
template <int RateParams::*Ticks>
Key<RateParams> rateKey(const std::string& name, const std::string& doc) {
  Key<RateParams> k{name, {}, NumberRule::positive(kMaxPhysicsRate_hz), doc};
  k.read = [](YamlSection& r, RateParams& rates, const KeyView& key) {
    const double fallback_hz = rates.physics_rate_hz / (rates.*Ticks);
    const double hz = r.number(key.name, fallback_hz, key.rule);
    const double ratio = rates.physics_rate_hz / hz;
    const double whole = std::round(ratio);
    if (whole < 1 || whole > kMaxTicks || std::abs(ratio - whole) > 1e-9 * ratio) {
      std::ostringstream msg;
      msg << "expected a rate that is physics_hz (" << rates.physics_rate_hz
          << " Hz) divided by a whole number of ticks, got " << hz << " Hz (" << ratio << " ticks)";
      r.fail(key.name, msg.str());
    }
    rates.*Ticks = static_cast<int>(whole);
  };
  k.write = [](const RateParams& rates) -> std::optional<YAML::Node> {
    return yamlScalar(roundTripText(rates.physics_rate_hz / (rates.*Ticks)));
  };
  return k;
}

}  // namespace

const KeyTable<Scenario>& scenarioTextKeys() {
  static const KeyTable<Scenario> t{
      "",
      {withNote<Scenario>({"name", &Scenario::name, kAny, "shown in summaries and videos"},
                          "file stem"),
       {"description", &Scenario::description, kAny,
        "one line, shown by `slungsim list` (shipped worlds must have one)"}}};
  return t;
}

const KeyTable<SimulationParams>& simulationKeys() {
  static const KeyTable<SimulationParams> t{
      "",
      {{"duration_s", &SimulationParams::duration_s, NumberRule::positive(kMaxDuration_s),
        "simulated time; a whole number of physics ticks"},
       {"gravity_m_s2", &SimulationParams::gravity_m_s2, NumberRule::nonNegative(100),
        "gravitational acceleration, along -z"},
       {"seed", &SimulationParams::seed, kAny,
        "one seed per scenario, split into named streams (input_noise, sensor_noise, "
        "timing_jitter, turbulence)"}}};
  return t;
}

const KeyTable<RateParams>& rateKeys() {
  static const KeyTable<RateParams> t{
      "rates",
      {{"physics_hz", &RateParams::physics_rate_hz, NumberRule::positive(kMaxPhysicsRate_hz),
        "one Bullet step per tick"},
       rateKey<&RateParams::control_period_ticks>(
           "control_hz", "must divide `physics_hz` into a whole number of ticks"),
       rateKey<&RateParams::log_period_ticks>("log_hz", "telemetry rate; same rule")}};
  return t;
}

namespace {

/// reference.waypoints: each waypoint's yaw defaults to the one before it (the first's to
/// reference.yaw_rad, read before this key), times strictly increase; the kind needs one or more.
void readWaypoints(YamlSection& s, ReferenceSpec& ref) {
  const KeyTable<Waypoint>& table = waypointKeys();
  const std::string key = sectionName(table.path);
  const std::string& time = nameOf(table, &Waypoint::t_s);
  ref.waypoints.clear();
  for (YamlSection& e : s.sections(key)) {
    Waypoint w;
    w.yaw_rad = ref.waypoints.empty() ? ref.yaw_rad : ref.waypoints.back().yaw_rad;
    readKeys(e, w, table);
    e.finish();  // first: a misspelt required key gets its "did you mean"
    for (const std::string& required : {time, nameOf(table, &Waypoint::position_W_m)}) {
      if (!e.has(required)) e.fail("", "expected key '" + required + "' in every waypoint");
    }
    if (!ref.waypoints.empty() && !(w.t_s > ref.waypoints.back().t_s)) {
      const auto [got, previous] = distinctNumberTexts(w.t_s, ref.waypoints.back().t_s);
      e.fail(time, "expected a time after the previous waypoint's (" + previous + " s), got " +
                       got + " s");
    }
    ref.waypoints.push_back(w);
  }
  if (ref.kind == ReferenceSpec::Kind::Waypoints && ref.waypoints.empty()) {
    if (s.has(key)) s.fail(key, "expected at least one waypoint, got an empty list");
    s.fail(nameOfCustom(referenceKeys(), KeyType::Text),
           "kind waypoints needs the list '" + key +
               "' of one or more waypoints ([{t_s: ..., position_m: [x, y, z]}, ...])");
  }
}

}  // namespace

const KeyTable<Waypoint>& waypointKeys() {
  static const KeyTable<Waypoint> t{
      "reference.waypoints[]",
      {withNote<Waypoint>({"t_s", &Waypoint::t_s, NumberRule::nonNegative(kMaxDuration_s),
                           "when the reference passes it; strictly increasing"},
                          "required"),
       withNote<Waypoint>({"position_m", &Waypoint::position_W_m, kAny, "where, world frame"},
                          "required"),
       withNote<Waypoint>({"yaw_rad", &Waypoint::yaw_rad, kHeading,
                           "heading there, reached along the same minimum-jerk profile"},
                          "the previous waypoint's (the first's: reference.yaw_rad)")}};
  return t;
}

namespace {

std::optional<YAML::Node> waypointsNode(const ReferenceSpec& ref) {
  if (ref.waypoints.empty()) return std::nullopt;  // as before the kind existed
  YAML::Node list(YAML::NodeType::Sequence);
  for (const Waypoint& w : ref.waypoints) list.push_back(*keysNode(w, waypointKeys()));
  return list;
}

}  // namespace

const KeyTable<ReferenceSpec>& referenceKeys() {
  const std::vector<std::string> moving = {"constant-velocity", "sawtooth-velocity"};
  static const KeyTable<ReferenceSpec> t = [&] {
    KeyTable<ReferenceSpec> r{
        "reference",
        {enumKey<ReferenceSpec>(
             "kind", &ReferenceSpec::kind, kReferenceKindNames,
             "every kind's keys are read whatever the kind, so `--set reference.kind=...` can "
             "switch"),
         {"position_m",
          &ReferenceSpec::position_W_m,
          kAny,
          "setpoint, or the start of the moving reference",
          {"setpoint", "constant-velocity", "sawtooth-velocity"}},
         {"yaw_rad", &ReferenceSpec::yaw_rad, kHeading,
          "heading; kind waypoints: the first waypoint's default"},
         {"start_s", &ReferenceSpec::start_s, NumberRule::nonNegative(kMaxDuration_s),
          "hold `position_m` until then", moving},
         {"velocity_m_s", &ReferenceSpec::velocity_W_m_s, kAny, "", {"constant-velocity"}},
         {"duration_s",
          &ReferenceSpec::duration_s,
          NumberRule::positive(kMaxDuration_s).orInfinity(),
          "then stop (an abrupt change, for the metrics); .inf: never",
          {"constant-velocity"}},
         {"direction",
          &ReferenceSpec::direction_W,
          kAny,
          "direction of travel (nonzero)",
          {"sawtooth-velocity"}},
         {"v_max_m_s",
          &ReferenceSpec::v_max_m_s,
          kPositive,
          "speed rises linearly 0 -> v_max over ramp_s, then drops to 0 at once",
          {"sawtooth-velocity"}},
         {"ramp_s", &ReferenceSpec::ramp_s, kPositive, "", {"sawtooth-velocity"}},
         {"hold_s",
          &ReferenceSpec::hold_s,
          kNonNegative,
          "hold at 0 after each drop",
          {"sawtooth-velocity"}},
         {"cycles",
          &ReferenceSpec::cycles,
          {1, static_cast<double>(kMaxSawtoothCycles)},
          "number of teeth",
          {"sawtooth-velocity"}},
         withNote(nested<ReferenceSpec>("waypoints", KeyType::List, {"waypoints"}, readWaypoints,
                                        waypointsNode,
                                        "timed waypoints (keys below) joined by the "
                                        "minimum-jerk spline, at rest at the first and the last"),
                  "[]")},
        "reference.kind"};
    for (Key<ReferenceSpec>& k : r.keys) {
      if (k.name != "direction") continue;
      k.read = [](YamlSection& s, ReferenceSpec& ref, const KeyView& key) {
        ref.direction_W = s.vector3(key.name, ref.direction_W, key.rule);
        if (!(ref.direction_W.norm() > 0)) s.fail(key.name, "expected a nonzero vector");
      };
    }
    return r;
  }();
  return t;
}

const KeyTable<InputNoiseParams>& inputNoiseKeys() {
  static const KeyTable<InputNoiseParams> t{
      "input_noise",
      {{"thrust_variance_N2", &InputNoiseParams::thrust_variance_N2, kNonNegative,
        "Gaussian white noise on the commanded thrust, drawn at each control update"},
       {"torque_variance_Nm2", &InputNoiseParams::torque_variance_Nm2, kNonNegative,
        "the same on each body torque component"}}};
  return t;
}

const KeyTable<DivergenceLimits>& limitKeys() {
  static const NumberRule touchdown = kNonNegative.orInfinity();
  static const KeyTable<DivergenceLimits> t{
      "limits",
      {{"max_distance_m", &DivergenceLimits::max_distance_m, kPositive,
        "from the origin; beyond it the run stops diverged (exit 3)"},
       {"max_speed_m_s", &DivergenceLimits::max_speed_m_s, kPositive, "the same for speed"},
       {"max_body_rate_rad_s", &DivergenceLimits::max_body_rate_rad_s, kPositive,
        "the same for the body rate"},
       {"max_touchdown_speed_m_s", &DivergenceLimits::max_touchdown_speed_m_s, touchdown,
        "a vehicle touching down faster than this ends the run crashed (exit 6); .inf: never"},
       {"max_load_touchdown_speed_m_s", &DivergenceLimits::max_load_touchdown_speed_m_s, touchdown,
        "the same for the load and a chain's links"}}};
  return t;
}

const KeyTable<SensorParams>& sensorKeys() {
  static const KeyTable<SensorParams> t = [] {
    KeyTable<SensorParams> s{
        "sensors",
        {{"alpha_noise_rad", &SensorParams::alpha_noise_rad, kNonNegative,
          "sigma on alpha and beta (the rod IMU)"},
         {"alpha_bias_rad", &SensorParams::alpha_bias_rad, kAny, "constant bias on alpha and beta"},
         {"alpha_rate_noise_rad_s", &SensorParams::alpha_rate_noise_rad_s, kNonNegative,
          "sigma on their rates"},
         {"alpha_rate_bias_rad_s", &SensorParams::alpha_rate_bias_rad_s, kAny,
          "bias on their rates"},
         {"position_noise_m", &SensorParams::position_noise_m, kNonNegative, "sigma per axis"},
         {"velocity_noise_m_s", &SensorParams::velocity_noise_m_s, kNonNegative, "sigma per axis"},
         {"attitude_noise_rad", &SensorParams::attitude_noise_rad, kNonNegative,
          "sigma of a small rotation about each body axis"},
         {"body_rate_noise_rad_s", &SensorParams::body_rate_noise_rad_s, kNonNegative,
          "sigma per axis"},
         {"latency_control_periods",
          &SensorParams::latency_control_periods,
          {0, static_cast<double>(kMaxLatencyControlPeriods)},
          "the controller sees the measurement of k control periods ago"},
         {"jitter_max_ticks",
          &SensorParams::jitter_max_ticks,
          {0, 0},
          "each command takes effect 0..J physics ticks late"}}};
    s.keys.back().domain_note = "a whole number in [0, control period in ticks - 1]";
    return s;
  }();
  return t;
}

const KeyTable<GroundParams>& groundKeys() {
  static const KeyTable<GroundParams> t{
      "ground",
      {{"enabled", &GroundParams::enabled, kAny,
        "a flat ground with contact for the vehicle and the load"},
       {"height_m", &GroundParams::height_m, kAny, "the plane z = height_m"},
       {"friction", &GroundParams::friction, NumberRule::nonNegative(10),
        "Coulomb coefficient against the ground"},
       {"restitution", &GroundParams::restitution, NumberRule::between(0, 1),
        "rebound speed / impact speed"}}};
  return t;
}

}  // namespace slungsim
