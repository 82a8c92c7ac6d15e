#include "worlds/ScenarioKeys.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "controllers/ControllerRegistry.hpp"
#include "engine/SlungPayload.hpp"
#include "worlds/AeroSection.hpp"
#include "worlds/PayloadSection.hpp"
#include "worlds/VehicleSection.hpp"

namespace slungsim {
namespace {

constexpr double kPi = 3.141592653589793;
const NumberRule kTilt = NumberRule::open(-kPi / 2, kPi / 2);
const NumberRule kHeading = NumberRule::between(-2 * kPi, 2 * kPi);
const NumberRule kPositive = NumberRule::positive();
const NumberRule kNonNegative = NumberRule::nonNegative();
const NumberRule kAny = NumberRule::any();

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

/// A text key naming one value of an enum, with its names in order.
template <class S, class E>
Key<S> enumKey(const std::string& name, E S::*member, std::vector<std::string> names,
               std::vector<E> values, const std::string& doc) {
  Key<S> k{name, {}, kAny, doc};
  k.type = KeyType::Text;
  k.choices = names;
  k.read = [member, names, values](YamlSection& s, S& target, const KeyView& key) {
    std::size_t current = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == target.*member) current = i;
    }
    const std::string v = s.text(key.name, names[current], names);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == v) target.*member = values[i];
    }
  };
  k.write = [member, names, values](const S& source) -> std::optional<YAML::Node> {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == source.*member) return yamlScalar(names[i]);
    }
    return std::nullopt;
  };
  return k;
}

/// A key whose default is not a value of S (it depends on the file).
template <class S>
Key<S> withNote(Key<S> k, const std::string& note) {
  k.default_note = note;
  return k;
}

/// A key written to scenario.yaml only when `when` holds for the resolved value.
template <class S>
Key<S> writtenIf(Key<S> k, std::function<bool(const S&)> when) {
  k.write = [k, when](const S& source) -> std::optional<YAML::Node> {
    if (!when(source)) return std::nullopt;
    Key<S> plain = k;
    plain.write = {};
    return keyValue(source, plain);
  };
  return k;
}

/// A mapping or list key read and written by the section's own code (listed by its sub-table).
template <class S>
Key<S> nested(const std::string& name, KeyType type, std::vector<std::string> kinds,
              std::function<void(YamlSection&, S&)> read,
              std::function<std::optional<YAML::Node>(const S&)> write,
              const std::string& doc = "") {
  Key<S> k{name, {}, kAny, doc};
  k.type = type;
  k.kinds = std::move(kinds);
  k.read = [read](YamlSection& s, S& target, const KeyView&) { read(s, target); };
  k.write = std::move(write);
  return k;
}

/// A mapping of every key of `table` in `source`.
template <class S>
std::optional<YAML::Node> keysNode(const S& source, const KeyTable<S>& table) {
  YAML::Node n(YAML::NodeType::Map);
  writeKeys(n, source, table);
  return n;
}

bool sameArms(const std::array<RotorArm, 4>& a, const std::array<RotorArm, 4>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].angle_rad != b[i].angle_rad || a[i].length_m != b[i].length_m ||
        a[i].spin != b[i].spin || a[i].thrust_axis_B != b[i].thrust_axis_B) {
      return false;
    }
  }
  return true;
}

}  // namespace

YamlSection vehicleScope(YamlSection& root) {
  if (!vehiclesAsList(root)) return root;
  return root.sections(kVehiclesKey).front();
}

KeyInfo vehiclesListInfo() {
  KeyInfo info;
  info.path = kVehiclesKey;
  info.type = KeyType::List;
  info.default_text = "[]";
  info.domain = "a list of one mapping (several vehicles are not built yet)";
  info.doc =
      "instead of `vehicle`, `initial` and `controller`: the vehicles as a list, each "
      "element holding the vehicle keys plus its own `initial` and `controller`";
  return info;
}

std::string sectionName(const std::string& table_path) {
  std::string name = table_path.substr(table_path.rfind('.') + 1);
  if (name.size() > 2 && name.ends_with("[]")) name.resize(name.size() - 2);
  return name;
}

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

const KeyTable<VehicleParams>& vehicleKeys() {
  static const KeyTable<VehicleParams> t{
      "vehicle",
      {{"mass_kg", &VehicleParams::mass_kg, kPositive, "M (Table 1)"},
       {"inertia_kgm2", &VehicleParams::inertia_B_kgm2, kPositive,
        "principal (Ixx, Iyy, Izz); not in the paper, typical for 0.6 kg, 0.16 m arms"},
       {"collision_radius_m", &VehicleParams::collision_radius_m, NumberRule::positive(100),
        "the sphere about the CoM that touches the ground (with `ground.enabled`)"},
       nested<VehicleParams>(
           "rotors", KeyType::Mapping, {},
           [](YamlSection& s, VehicleParams& v) { readRotors(s, v.rotors); },
           [](const VehicleParams& v) { return keysNode(v.rotors, rotorKeys()); })}};
  return t;
}

const KeyTable<RotorParams>& rotorKeys() {
  static const KeyTable<RotorParams> t = [] {
    KeyTable<RotorParams> r{
        "vehicle.rotors",
        {{"arm_length_m", &RotorParams::arm_length_m, kPositive,
          "d (Table 1): CoM to each rotor (unless an arm gives its own `length_m`)"},
         {"max_thrust_N", &RotorParams::max_thrust_N, kPositive,
          "per rotor, range [0, max] (thrust/weight 2.3)"},
         {"motor_time_constant_s", &RotorParams::motor_time_constant_s, kNonNegative,
          "first-order lag on each rotor force; 0 = ideal (the paper's model)"},
         {"yaw_moment_per_thrust_m", &RotorParams::yaw_moment_per_thrust_m, kPositive,
          "reaction torque per newton of rotor force"},
         {"thrust_coefficient_N_s2", &RotorParams::thrust_coefficient_N_s2, kPositive,
          "f = k w^2, used only to report rotor speed (video)"}}};
    Key<RotorParams> layout{
        "layout",
        {},
        kAny,
        "`plus`: the paper's \"+\", rotor 1 at +y, 2 at −y, 3 at −x, 4 at +x, rotors 1 and 2 "
        "clockwise seen from above, 3 and 4 counter-clockwise; `x`: the same turned 45° "
        "counter-clockwise, 1 at 135° (rear left), 2 at −45° (front right), 3 at −135° (rear "
        "right), 4 at 45° (front left), each keeping its spin"};
    layout.type = KeyType::Text;
    layout.choices = {"plus", "x"};
    layout.read = [](YamlSection& s, RotorParams& p, const KeyView& k) {
      p.arms = s.text(k.name, k.choices[0], k.choices) == "x" ? xLayout() : plusLayout();
    };
    layout.write = [](const RotorParams& p) -> std::optional<YAML::Node> {
      if (sameArms(p.arms, plusLayout())) return yamlScalar("plus");
      if (sameArms(p.arms, xLayout())) return yamlScalar("x");
      return std::nullopt;  // written as `arms`
    };
    r.keys.push_back(layout);
    Key<RotorParams> arms = nested<RotorParams>(
        "arms", KeyType::List, {},
        [](YamlSection& s, RotorParams& p) {
          readRotorArms(s, p, nameOfCustom(rotorKeys(), KeyType::List));
        },
        [](const RotorParams& p) -> std::optional<YAML::Node> {
          if (sameArms(p.arms, plusLayout()) || sameArms(p.arms, xLayout())) return std::nullopt;
          YAML::Node list(YAML::NodeType::Sequence);
          for (const RotorArm& arm : p.arms) list.push_back(*keysNode(arm, armKeys()));
          return list;
        });
    arms.doc =
        "instead of `layout` (not both): exactly 4 rotors in rotor order (keys `arms[].*`). The "
        "layout must produce thrust, roll, pitch and yaw independently (its effectiveness matrix "
        "must be invertible: e.g. four rotors of one spin are rejected at `rotors.arms`)";
    r.keys.push_back(arms);
    return r;
  }();
  return t;
}

const KeyTable<RotorArm>& armKeys() {
  static const KeyTable<RotorArm> t = [] {
    KeyTable<RotorArm> a{"vehicle.rotors.arms[]", {}};
    Key<RotorArm> deg{"angle_deg",
                      {},
                      NumberRule::between(-360, 360),
                      "the arm's azimuth from +x_B toward +y_B (exactly one of angle_deg and "
                      "angle_rad)"};
    deg.read = [](YamlSection& s, RotorArm& arm, const KeyView& k) {
      if (s.has(k.name)) arm.angle_rad = s.number(k.name, 0.0, k.rule) * kPi / 180.0;
    };
    deg.write = [](const RotorArm&) -> std::optional<YAML::Node> { return std::nullopt; };
    deg.default_note = "required";
    a.keys.push_back(deg);
    Key<RotorArm> rad{"angle_rad", &RotorArm::angle_rad, kHeading, "the same azimuth in radians"};
    rad.read = [](YamlSection& s, RotorArm& arm, const KeyView& k) {
      if (s.has(k.name)) arm.angle_rad = s.number(k.name, 0.0, k.rule);
    };
    rad.default_note = "required";
    a.keys.push_back(rad);
    Key<RotorArm> spin{"spin", {}, kAny, "cw or ccw, seen from above (required)"};
    spin.type = KeyType::Text;
    spin.choices = {"cw", "ccw"};
    spin.default_note = "required";
    spin.read = [](YamlSection& s, RotorArm& arm, const KeyView& k) {
      if (!s.has(k.name)) s.fail("", "expected key '" + k.name + "' (cw or ccw, seen from above)");
      arm.spin = s.text(k.name, "", k.choices) == "ccw" ? +1 : -1;
    };
    spin.write = [](const RotorArm& arm) -> std::optional<YAML::Node> {
      return yamlScalar(arm.spin > 0 ? "ccw" : "cw");
    };
    a.keys.push_back(spin);
    a.keys.push_back(
        writtenIf<RotorArm>({"length_m", &RotorArm::length_m, NumberRule::positive(100),
                             "hub distance from the CoM (0: `arm_length_m`)"},
                            [](const RotorArm& arm) { return arm.length_m > 0; }));
    Key<RotorArm> axis{"thrust_axis", &RotorArm::thrust_axis_B, kAny,
                       "body-frame thrust direction (normalised; z > 0)"};
    axis.read = [](YamlSection& s, RotorArm& arm, const KeyView& k) {
      const Eigen::Vector3d v = s.vector3(k.name, arm.thrust_axis_B, k.rule);
      if (!(v.norm() > 0) || !(v.z() > 0)) {
        s.fail(k.name, "expected a nonzero vector with a positive z component (body frame), got [" +
                           numberText(v.x()) + ", " + numberText(v.y()) + ", " + numberText(v.z()) +
                           "]");
      }
      arm.thrust_axis_B = v.normalized();
    };
    a.keys.push_back(axis);
    return a;
  }();
  return t;
}

const KeyTable<PayloadParams>& payloadKeys() {
  static const KeyTable<PayloadParams> t{
      "payload",
      {enumKey<PayloadParams, PayloadKind>(
           "kind", &PayloadParams::kind, {"rod", "chain", "cable"},
           {PayloadKind::Rod, PayloadKind::Chain, PayloadKind::Cable},
           "what hangs under the vehicle: the paper's rigid rod on a hinge, rigid links on ball "
           "joints, or a massless line that can go slack"),
       {"mass_kg", &PayloadParams::mass_kg, kPositive,
        "m (Table 1): the load, a point mass unless `bob_radius_m` > 0"},
       {"bob_radius_m", &PayloadParams::bob_radius_m, kNonNegative,
        "the load's solid-sphere inertia 2/5 m r^2 and contact radius (0 = point mass)"},
       {"hinge_offset_m", &PayloadParams::hinge_offset_m, kNonNegative,
        "the attachment below the vehicle CoM (0 = the paper's model)"},
       {"rod_length_m",
        &PayloadParams::rod_length_m,
        kPositive,
        "l (Table 1), hinge to mass centre",
        {"rod"}},
       {"rod_mass_kg",
        &PayloadParams::rod_mass_kg,
        kNonNegative,
        "uniform thin rod (0 = massless, the paper's model)",
        {"rod"}},
       {"beta_enabled",
        &PayloadParams::beta_enabled,
        kAny,
        "unlock the second hinge (beta); the paper locks it with a bearing",
        {"rod"}},
       {"bearing_friction_Nm_s",
        &PayloadParams::bearing_friction_Nm_s,
        kNonNegative,
        "viscous friction on the hinge (rod) or on every joint's three rates (chain)",
        {"rod", "chain"}},
       nested<PayloadParams>(
           "alpha_limit", KeyType::Mapping, {"rod"},
           [](YamlSection& s, PayloadParams& p) { readSection(s, p, alphaLimitKeys()); },
           [](const PayloadParams& p) { return keysNode(p, alphaLimitKeys()); }),
       nested<PayloadParams>(
           "links", KeyType::List, {"chain"},
           [](YamlSection& s, PayloadParams& p) {
             readChain(s, p, nameOf(uniformChainKeys(), &UniformChain::links));
           },
           [](const PayloadParams& p) -> std::optional<YAML::Node> {
             YAML::Node list(YAML::NodeType::Sequence);
             for (const ChainLink& link : p.chain) list.push_back(*keysNode(link, chainLinkKeys()));
             return list;
           }),
       nested<PayloadParams>(
           "elastic", KeyType::Mapping, {"cable"},
           [](YamlSection& s, PayloadParams& p) { readElastic(s, p.cable); },
           [](const PayloadParams& p) { return keysNode(p.cable, elasticKeys()); })},
      "payload.kind"};
  return t;
}

const KeyTable<PayloadParams>& alphaLimitKeys() {
  static const KeyTable<PayloadParams> t{
      "payload.alpha_limit",
      {{"enabled",
        &PayloadParams::alpha_limit_enabled,
        kAny,
        "mechanical stop on the hinge angle (joint-limit constraint)",
        {"rod"}},
       {"angle_rad",
        &PayloadParams::alpha_limit_rad,
        {0.0, kPi, true, false},
        "bound on the hinge angle relative to the body",
        {"rod"}},
       {"fatal",
        &PayloadParams::alpha_limit_fatal,
        kAny,
        "hitting the stop ends the run (status rod_limit_hit, exit 4)",
        {"rod"}}},
      "payload.kind"};
  return t;
}

const KeyTable<UniformChain>& uniformChainKeys() {
  static const KeyTable<UniformChain> t = [] {
    KeyTable<UniformChain> c{
        "payload",
        {{"links",
          &UniformChain::links,
          {1, static_cast<double>(SlungPayload::kMaxChainLinks)},
          "a count N of equal links, or a list of links top to bottom (keys `links[].*`); "
          "every link but the last needs mass",
          {"chain"}},
         {"length_m",
          &UniformChain::length_m,
          kPositive,
          "with a count: the whole chain's length, split evenly",
          {"chain"}},
         {"line_mass_kg",
          &UniformChain::line_mass_kg,
          kNonNegative,
          "with a count: the whole line's mass, spread along the links",
          {"chain"}},
         {"link_mass_kg",
          &UniformChain::link_mass_kg,
          kNonNegative,
          "with a count: a point mass at each link's lower end (a count > 1 needs this or "
          "`line_mass_kg`)",
          {"chain"}}},
        "payload.kind"};
    for (Key<UniformChain>& k : c.keys) {  // scenario.yaml writes the list form
      k.write = [](const UniformChain&) -> std::optional<YAML::Node> { return std::nullopt; };
    }
    return c;
  }();
  return t;
}

const KeyTable<ChainLink>& chainLinkKeys() {
  static const KeyTable<ChainLink> t{
      "payload.links[]",
      {{"length_m", &ChainLink::length_m, kPositive, "the link's length", {"chain"}},
       {"mass_kg", &ChainLink::end_mass_kg, kNonNegative, "point mass at its lower end", {"chain"}},
       {"line_mass_kg", &ChainLink::line_mass_kg, kNonNegative, "uniform along it", {"chain"}}},
      "payload.kind"};
  return t;
}

const KeyTable<CableParams>& cableKeys() {
  static const KeyTable<CableParams> t{"payload",
                                       {{"length_m",
                                         &CableParams::length_m,
                                         kPositive,
                                         "attachment to the load's centre when taut",
                                         {"cable"}}},
                                       "payload.kind"};
  return t;
}

const KeyTable<CableParams>& elasticKeys() {
  static const KeyTable<CableParams> t{
      "payload.elastic",
      {{"stiffness_EA_N",
        &CableParams::stiffness_EA_N,
        NumberRule::nonNegative(1e12),
        "axial stiffness E*A; 0 = inextensible (a unilateral constraint); elastic: "
        "sqrt(EA/L/mu) dt <= 1 (mu the reduced mass of vehicle and load)",
        {"cable"}},
       writtenIf<CableParams>({"damping_ratio",
                               &CableParams::damping_ratio,
                               NumberRule::nonNegative(100.0),
                               "of the line's axial mode (needs `stiffness_EA_N` > 0)",
                               {"cable"}},
                              [](const CableParams& c) { return c.stiffness_EA_N > 0; })},
      "payload.kind"};
  return t;
}

const KeyTable<InitialState>& initialKeys() {
  static const KeyTable<InitialState> t{
      "initial",
      {{"position_m", &InitialState::p_W_m, kAny, "vehicle CoM, world frame (Table 1)"},
       {"velocity_m_s", &InitialState::v_W_m_s, kAny, "world frame"},
       {"roll_rad", &InitialState::roll_rad, kTilt, ""},
       {"pitch_rad", &InitialState::pitch_rad, kTilt, "theta(0) (Table 1)"},
       {"yaw_rad", &InitialState::yaw_rad, kHeading, ""},
       {"body_rate_rad_s", &InitialState::w_B_rad_s, kAny, "body frame"},
       {"alpha_rad", &InitialState::alpha_rad, kTilt,
        "absolute payload angle in x-z; the start must lie inside the hinge stop"},
       {"alpha_rate_rad_s", &InitialState::alpha_rate_rad_s, kAny, ""},
       {"beta_rad", &InitialState::beta_rad, kTilt,
        "absolute angle in y-z (0 while `payload.beta_enabled` is false)"},
       {"beta_rate_rad_s", &InitialState::beta_rate_rad_s, kAny, ""},
       writtenIf<InitialState>(
           {"load_distance_m",
            &InitialState::load_distance_m,
            kPositive,
            "attachment-to-load distance at the start (0.001 x the length up to it; default the "
            "length, taut): shorter starts the line slack",
            {"cable"}},
           [](const InitialState& i) { return i.load_distance_m > 0; })},
      "payload.kind"};
  return t;
}

const KeyTable<ControllerChoice>& controllerKeys() {
  static const KeyTable<ControllerChoice> t = [] {
    const ControllerRegistry& registry = ControllerRegistry::builtIn();
    KeyTable<ControllerChoice> c{"controller", {}};
    Key<ControllerChoice> name{"name", &ControllerChoice::name, kAny,
                               "the control law, one of `slungsim list`"};
    for (const auto& e : registry.entries()) name.choices.push_back(e.name);
    c.keys.push_back(name);
    // `--set controller.name=X` switches the law: the file's preset and gains belong to the law
    // it named and are dropped; presets and gains given with --set still apply (and are checked).
    Key<ControllerChoice> preset{
        "preset", {}, kAny, "a named gain set of that controller (`slungsim list --gains`)"};
    preset.type = KeyType::Text;
    preset.default_note = "none";
    preset.read = [](YamlSection& s, ControllerChoice& choice, const KeyView& k) {
      const bool switched = s.overridden(controllerKeys().keys.front().name);
      const ControllerEntry* entry = ControllerRegistry::builtIn().find(choice.name);
      std::vector<std::string> presets;
      for (const auto& [preset_name, unused] : entry->presets) presets.push_back(preset_name);
      if (switched && !s.overridden(k.name)) {
        s.ignore(k.name);
      } else {
        choice.preset = s.text(k.name, choice.preset,
                               presets.empty() ? std::vector<std::string>{"(none)"} : presets);
      }
    };
    preset.write = [](const ControllerChoice& choice) -> std::optional<YAML::Node> {
      if (choice.preset.empty()) return std::nullopt;
      return yamlScalar(choice.preset);
    };
    c.keys.push_back(preset);
    Key<ControllerChoice> gains{"gains",
                                {},
                                kAny,
                                "gain overrides, checked against the law's gain table "
                                "(controller.gains.* below)"};
    gains.type = KeyType::Mapping;
    gains.default_note = "{}";
    gains.read = [](YamlSection& s, ControllerChoice& choice, const KeyView& k) {
      const bool switched = s.overridden(controllerKeys().keys.front().name);
      const ControllerEntry* entry = ControllerRegistry::builtIn().find(choice.name);
      YamlSection g = s.section(k.name);
      for (const std::string& key : g.keys()) {
        if (switched && !g.overridden(key)) {
          g.ignore(key);
          continue;
        }
        if (const GainSpec* spec = entry->gain(key)) {
          choice.gains[key] = g.number(spec->name, spec->default_value, spec->domain);
        }
      }
      std::vector<std::string> gain_names;  // only this law's gains are offered as "did you mean"
      for (const GainSpec& spec : entry->gains) gain_names.push_back(spec.name);
      g.addKnownKeys(gain_names);
      g.finish();
    };
    gains.write = [](const ControllerChoice& choice) -> std::optional<YAML::Node> {
      const ControllerEntry* entry = ControllerRegistry::builtIn().find(choice.name);
      YAML::Node n(YAML::NodeType::Map);
      for (const auto& [gain, value] : entry->resolveGains(choice.preset, choice.gains)) {
        n[gain] = yamlScalar(roundTripText(value));
      }
      return n;
    };
    c.keys.push_back(gains);
    return c;
  }();
  return t;
}

const KeyTable<ReferenceSpec>& referenceKeys() {
  using Kind = ReferenceSpec::Kind;
  const std::vector<std::string> moving = {"constant-velocity", "sawtooth-velocity"};
  static const KeyTable<ReferenceSpec> t = [&] {
    KeyTable<ReferenceSpec> r{
        "reference",
        {enumKey<ReferenceSpec, Kind>(
             "kind", &ReferenceSpec::kind, {"setpoint", "constant-velocity", "sawtooth-velocity"},
             {Kind::Setpoint, Kind::ConstantVelocity, Kind::SawtoothVelocity},
             "every kind's keys are read whatever the kind, so `--set reference.kind=...` can "
             "switch"),
         {"position_m", &ReferenceSpec::position_W_m, kAny,
          "setpoint, or the start of the moving reference"},
         {"yaw_rad", &ReferenceSpec::yaw_rad, kHeading, ""},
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
          {"sawtooth-velocity"}}},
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

const KeyTable<MeanWindParams>& meanWindKeys() {
  static const KeyTable<MeanWindParams> t{
      "wind.mean",
      {writtenIf<MeanWindParams>(
           {"velocity_m_s", &MeanWindParams::velocity_W_m_s, NumberRule::any(kMaxWind_m_s),
            "air velocity, world frame; or:"},
           [](const MeanWindParams& w) { return !w.velocity_W_m_s.isZero(0.0); }),
       writtenIf<MeanWindParams>(
           {"speed_m_s", &MeanWindParams::speed_m_s, NumberRule::nonNegative(kMaxWind_m_s),
            "horizontal speed, with the direction it blows FROM:"},
           [](const MeanWindParams& w) { return w.velocity_W_m_s.isZero(0.0); }),
       writtenIf<MeanWindParams>(
           {"from_azimuth_deg", &MeanWindParams::from_azimuth_deg, NumberRule::between(-360, 360),
            "0 = from +x, 90 = from +y"},
           [](const MeanWindParams& w) { return w.velocity_W_m_s.isZero(0.0); })}};
  return t;
}

const KeyTable<GustParams>& gustKeys() {
  static const KeyTable<GustParams> t{
      "wind.gusts[]",
      {enumKey<GustParams, GustShape>("shape", &GustParams::shape, {"ramp_hold", "return_to_zero"},
                                      {GustShape::RampHold, GustShape::ReturnToZero},
                                      "1-cosine gust (MIL-F-8785C)"),
       {"onset_s", &GustParams::onset_s, NumberRule::nonNegative(kMaxDuration_s), "gust starts"},
       writtenIf<GustParams>(
           {"duration_s", &GustParams::duration_s, NumberRule::nonNegative(kMaxDuration_s),
            "ramp time d, onset to peak; or:"},
           [](const GustParams& g) { return g.duration_s > 0; }),
       writtenIf<GustParams>({"length_m", &GustParams::length_m, kNonNegative,
                              "gust length, crossed at `reference_airspeed_m_s`"},
                             [](const GustParams& g) { return !(g.duration_s > 0); }),
       {"reference_airspeed_m_s", &GustParams::reference_airspeed_m_s,
        NumberRule::positive(kMaxWind_m_s), "speed through the gust, for `length_m`"},
       {"amplitude_m_s", &GustParams::amplitude_W_m_s, NumberRule::any(kMaxWind_m_s),
        "peak, world frame"}}};
  return t;
}

const KeyTable<DrydenParams>& turbulenceKeys() {
  static const KeyTable<DrydenParams> t{
      "wind.turbulence",
      {writtenIf<DrydenParams>(
           {"wind20ft_m_s", &DrydenParams::wind20ft_m_s, NumberRule::nonNegative(kMaxWind_m_s),
            "Dryden, MIL-HDBK-1797 low altitude from W20; or `sigma_m_s`"},
           [](const DrydenParams& d) { return d.sigma_m_s.isZero(0.0); }),
       {"altitude_m", &DrydenParams::altitude_m, kPositive, "h for the MIL formulas"},
       writtenIf<DrydenParams>({"sigma_m_s", &DrydenParams::sigma_m_s,
                                NumberRule::nonNegative(kMaxWind_m_s), "explicit (u, v, w) RMS"},
                               [](const DrydenParams& d) { return !d.sigma_m_s.isZero(0.0); }),
       {"scale_length_m", &DrydenParams::scale_length_m, kNonNegative,
        "explicit (L_u, L_v, L_w); all 0 = MIL"},
       {"airspeed_m_s", &DrydenParams::airspeed_m_s, NumberRule::nonNegative(kMaxWind_m_s),
        "V in L/V; 0 = the mean wind speed"},
       {"min_airspeed_m_s", &DrydenParams::min_airspeed_m_s, NumberRule::positive(kMaxWind_m_s),
        "floor on V, for hover"}}};
  return t;
}

const KeyTable<ShearParams>& shearKeys() {
  static const KeyTable<ShearParams> t{
      "wind.shear",
      {enumKey<ShearParams, ShearKind>(
           "kind", &ShearParams::kind, {"none", "power_law", "logarithmic"},
           {ShearKind::None, ShearKind::PowerLaw, ShearKind::Logarithmic},
           "height profile of the mean wind"),
       {"exponent", &ShearParams::exponent, NumberRule::nonNegative(10), "power law"},
       {"reference_height_m", &ShearParams::reference_height_m, kPositive,
        "where the mean wind is as given"},
       {"roughness_length_m", &ShearParams::roughness_length_m, kPositive,
        "z0 of the logarithmic profile, below `reference_height_m`"}}};
  return t;
}

const KeyTable<WindParams>& windKeys() {
  static const KeyTable<WindParams> t{
      "wind",
      {nested<WindParams>(
           "mean", KeyType::Mapping, {}, [](YamlSection& s, WindParams& w) { readMeanWind(s, w); },
           [](const WindParams& w) { return keysNode(w.mean, meanWindKeys()); }),
       nested<WindParams>(
           "gusts", KeyType::List, {},
           [](YamlSection& s, WindParams& w) { readGusts(s, w, sectionName(gustKeys().path)); },
           [](const WindParams& w) -> std::optional<YAML::Node> {
             YAML::Node list(YAML::NodeType::Sequence);
             for (const GustParams& g : w.gusts) list.push_back(*keysNode(g, gustKeys()));
             return list;
           },
           "a list of discrete gusts (keys below), default none"),
       nested<WindParams>(
           "turbulence", KeyType::Mapping, {},
           [](YamlSection& s, WindParams& w) { readTurbulence(s, w); },
           [](const WindParams& w) { return keysNode(w.turbulence, turbulenceKeys()); }),
       nested<WindParams>(
           "shear", KeyType::Mapping, {}, [](YamlSection& s, WindParams& w) { readShear(s, w); },
           [](const WindParams& w) { return keysNode(w.shear, shearKeys()); })}};
  return t;
}

const KeyTable<DragParams>& dragKeys() {
  static const KeyTable<DragParams> t{
      "drag",
      {{"air_density_kg_m3", &DragParams::air_density_kg_m3, kPositive, "rho"},
       {"vehicle_cd_area_m2", &DragParams::vehicle_cd_area_B_m2, kNonNegative,
        "vehicle Cd*A per body axis"},
       {"mass_cd", &DragParams::mass_cd, kNonNegative, "load drag coefficient (sphere)"},
       {"mass_diameter_m", &DragParams::mass_diameter_m, kNonNegative,
        "load diameter; 0 = no drag on the load"},
       {"rod_cd", &DragParams::rod_cd, kNonNegative,
        "rod drag coefficient (cylinder in cross-flow, normal component only)"},
       {"rod_diameter_m", &DragParams::rod_diameter_m, kNonNegative, "0 = no rod drag"},
       {"rotor_drag_N_s_m", &DragParams::rotor_drag_coefficients_B_N_s_m, kNonNegative,
        "linear rotor drag -R D R^T v_rel, body axes"}}};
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

namespace slungsim {
namespace {

template <class S>
std::vector<KeyInfo> listed(const KeyTable<S>& table, const S& defaults = S{}) {
  std::vector<KeyInfo> out;
  for (const KeyInfo& info : keyInfos(table, defaults)) {
    const bool container = info.type == KeyType::Mapping || info.type == KeyType::List;
    if (container && (info.doc.empty() || info.path.ends_with(".gains"))) continue;
    out.push_back(info);
  }
  return out;
}

template <class... Lists>
std::vector<KeyInfo> joined(Lists... lists) {
  std::vector<KeyInfo> out;
  (out.insert(out.end(), lists.begin(), lists.end()), ...);
  return out;
}

/// A section whose keys are one table over one part of the scenario.
template <class S>
ScenarioSection plainSection(const KeyTable<S>& (*table)(), S& (*part)(Scenario&)) {
  return {table().path,
          [table, part](YamlSection& root, Scenario& sc) { readSection(root, part(sc), table()); },
          [table, part](YAML::Node root, const Scenario& sc) {
            YAML::Node n(YAML::NodeType::Map);
            writeKeys(n, part(const_cast<Scenario&>(sc)), table());
            root[table().path] = n;
          },
          [table] { return listed(table()); }};
}

void readController(YamlSection& root, Scenario& sc) {
  ControllerChoice& c = sc.controller;
  YamlSection s = readSection(root, c, controllerKeys());
  try {
    (void)ControllerRegistry::builtIn().find(c.name)->resolveGains(c.preset, c.gains);
  } catch (const std::invalid_argument& e) {
    s.fail("", e.what());
  }
}

/// The jitter's bound is the control period (rates.control_hz), known once the rates are read.
void readSensors(YamlSection& root, Scenario& sc) {
  KeyTable<SensorParams> table = sensorKeys();
  for (Key<SensorParams>& k : table.keys) {
    if (k.name == nameOf(table, &SensorParams::jitter_max_ticks)) {
      k.rule.hi = sc.setup.sim.rates.control_period_ticks - 1;
    }
  }
  readSection(root, sc.setup.sensors, table);
}

/// The `vehicles:` list: each element holds the vehicle keys plus its own `initial:` and
/// `controller:`. One element is the same vehicle as `vehicle:` with top-level `initial:` and
/// `controller:`; the two forms do not mix.
void readVehicles(YamlSection& root, Scenario& sc) {
  VehicleSetup& v = sc.setup.vehicles[0];
  if (!vehiclesAsList(root)) {
    readVehicleSection(root, v.params);
    return;
  }
  const std::string& list = kVehiclesKey;
  for (const std::string& single :
       {vehicleKeys().path, initialKeys().path, controllerKeys().path}) {
    if (root.has(single)) {
      root.fail(list, "give either '" + list + "' (each element with its own '" +
                          initialKeys().path + "' and '" + controllerKeys().path + "') or '" +
                          vehicleKeys().path + "' with top-level '" + initialKeys().path +
                          "' and '" + controllerKeys().path + "', not both (found '" + single +
                          "' too)");
    }
  }
  std::vector<YamlSection> elements = root.sections(list);
  if (elements.size() > 1) {
    root.fail(list,
              "several vehicles need a payload that several lines can carry (not built "
              "yet); give one element, got " +
                  std::to_string(elements.size()));
  }
  if (elements.empty()) root.fail(list, "expected a list of one vehicle, got an empty list");
  YamlSection& e = elements[0];
  readKeys(e, v.params, vehicleKeys());
  readSection(e, v.initial, initialKeys());
  readController(e, sc);
  e.finish();
}

template <class S>
void writeSection(YAML::Node root, const S& part, const KeyTable<S>& table,
                  const std::string& kind = "") {
  YAML::Node n(YAML::NodeType::Map);
  writeKeys(n, part, table, kind);
  root[sectionName(table.path)] = n;
}

}  // namespace

const std::vector<ScenarioSection>& scenarioSections() {
  static const std::vector<ScenarioSection> sections = {
      {"",
       [](YamlSection& root, Scenario& sc) {
         readKeys(root, sc, scenarioTextKeys());
         readKeys(root, sc.setup.sim, simulationKeys());
       },
       [](YAML::Node root, const Scenario& sc) {
         writeKeys(root, sc, scenarioTextKeys());
         writeKeys(root, sc.setup.sim, simulationKeys());
       },
       [] { return joined(listed(scenarioTextKeys()), listed(simulationKeys())); }},
      plainSection<RateParams>(rateKeys,
                               [](Scenario& sc) -> RateParams& { return sc.setup.sim.rates; }),
      {"vehicle", readVehicles,
       [](YAML::Node root, const Scenario& sc) {  // the one-vehicle form
         writeSection(root, sc.setup.vehicles[0].params, vehicleKeys());
       },
       [] {
         return joined(listed(vehicleKeys()), listed(rotorKeys()), listed(armKeys()),
                       std::vector<KeyInfo>{vehiclesListInfo()});
       }},
      {"payload",
       [](YamlSection& root, Scenario& sc) { readPayloadSection(root, sc.setup.payload); },
       [](YAML::Node root, const Scenario& sc) {
         const PayloadParams& p = sc.setup.payload;
         const std::string kind = payloadKindName(p.kind);
         YAML::Node n(YAML::NodeType::Map);
         writeKeys(n, p, payloadKeys(), kind);
         writeKeys(n, p.cable, cableKeys(), kind);
         root[payloadKeys().path] = n;
       },
       [] {
         return joined(listed(payloadKeys()), listed(alphaLimitKeys()), listed(uniformChainKeys()),
                       listed(chainLinkKeys()), listed(cableKeys()), listed(elasticKeys()));
       }},
      {"initial",
       [](YamlSection& root, Scenario& sc) {
         if (!vehiclesAsList(root)) readSection(root, sc.setup.vehicles[0].initial, initialKeys());
       },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.setup.vehicles[0].initial, initialKeys());
       },
       [] { return listed(initialKeys()); }},
      {"controller",
       [](YamlSection& root, Scenario& sc) {
         if (!vehiclesAsList(root)) readController(root, sc);
       },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.controller, controllerKeys());
       },
       [] { return listed(controllerKeys()); }},
      plainSection<ReferenceSpec>(referenceKeys,
                                  [](Scenario& sc) -> ReferenceSpec& { return sc.reference; }),
      plainSection<InputNoiseParams>(
          inputNoiseKeys,
          [](Scenario& sc) -> InputNoiseParams& { return sc.setup.sim.input_noise; }),
      plainSection<DivergenceLimits>(
          limitKeys, [](Scenario& sc) -> DivergenceLimits& { return sc.setup.sim.limits; }),
      {"sensors", readSensors,
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.setup.sensors, sensorKeys());
       },
       [] { return listed(sensorKeys()); }},
      {"wind", [](YamlSection& root, Scenario& sc) { readAeroSections(root, sc.setup.aero); },
       [](YAML::Node root, const Scenario& sc) {
         writeSection(root, sc.setup.aero.wind, windKeys());
         writeSection(root, sc.setup.aero.drag, dragKeys());
       },
       [] {
         return joined(listed(meanWindKeys()), listed(windKeys()), listed(gustKeys()),
                       listed(turbulenceKeys()), listed(shearKeys()), listed(dragKeys()));
       }},
      plainSection<GroundParams>(groundKeys,
                                 [](Scenario& sc) -> GroundParams& { return sc.setup.sim.ground; }),
  };
  return sections;
}

}  // namespace slungsim
