// The key tables of the vehicle: `vehicle`, its rotors and arms, `initial` and `controller`.
#include "worlds/ScenarioKeys.hpp"

#include "controllers/ControllerRegistry.hpp"
#include "worlds/ScenarioKeyRows.hpp"
#include "worlds/VehicleSection.hpp"

namespace slungsim {

using namespace scenario_keys;  // the private helpers of Scenario*Keys.cpp

namespace {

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
           [](const VehicleParams& v) { return keysNode(v.rotors, rotorKeys()); }),
       nested<VehicleParams>(
           "faults", KeyType::List, {},
           [](YamlSection& s, VehicleParams& v) {
             readRotorFaults(s, v, sectionName(faultKeys().path));
           },
           [](const VehicleParams& v) -> std::optional<YAML::Node> {
             if (v.faults.empty()) return std::nullopt;  // worlds without faults: as before
             YAML::Node list(YAML::NodeType::Sequence);
             for (const RotorFault& f : v.faults) list.push_back(*keysNode(f, faultKeys()));
             return list;
           },
           "rotors that fail during the run (keys below), default none: from `at_s` on, the "
           "rotor delivers `thrust_fraction` of its motor's force and reaction torque; the "
           "controller is not told (its mixer keeps commanding the rotor)")}};
  return t;
}

const KeyTable<RotorFault>& faultKeys() {
  static const KeyTable<RotorFault> t = [] {
    KeyTable<RotorFault> f{"vehicle.faults[]", {}};
    Key<RotorFault> rotor{"rotor", &RotorFault::rotor, NumberRule::between(1, kRotorCount),
                          "the failing rotor, numbered as the layout (telemetry f1..f4)"};
    rotor.read = [](YamlSection& s, RotorFault& fault, const KeyView& k) {
      if (!s.has(k.name))
        s.fail("", "expected key '" + k.name + "' (1 to 4, the layout's numbering)");
      fault.rotor =
          s.integer(k.name, fault.rotor, static_cast<int>(k.rule.lo), static_cast<int>(k.rule.hi));
    };
    rotor.default_note = "required";
    f.keys.push_back(rotor);
    Key<RotorFault> at{"at_s", &RotorFault::at_s, NumberRule::nonNegative(kMaxDuration_s),
                       "when it fails: from the first physics tick at or after it"};
    at.read = [](YamlSection& s, RotorFault& fault, const KeyView& k) {
      if (!s.has(k.name)) s.fail("", "expected key '" + k.name + "' (when the rotor fails, s)");
      fault.at_s = s.number(k.name, fault.at_s, k.rule);
    };
    at.default_note = "required";
    f.keys.push_back(at);
    f.keys.push_back({"thrust_fraction", &RotorFault::thrust_fraction, NumberRule::between(0, 1),
                      "share of the thrust still delivered; 0 = fully failed. A later fault of the "
                      "same rotor replaces it"});
    return f;
  }();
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

}  // namespace slungsim
