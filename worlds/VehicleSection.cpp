#include "worlds/VehicleSection.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/Mixer.hpp"
#include "engine/VehicleModel.hpp"
#include "worlds/ScenarioKeys.hpp"

namespace slungsim {
void readRotorArms(YamlSection& r, RotorParams& p, const std::string& key) {
  if (!r.has(key)) return;
  const std::string& layout = nameOfCustom(rotorKeys(), KeyType::Text);
  if (r.has(layout)) r.fail(key, "give either " + layout + " or " + key + ", not both");
  std::vector<YamlSection> arms = r.sections(key);
  if (arms.size() != p.arms.size()) {
    r.fail(key, "expected a list of 4 rotors (the vehicle has four), got " +
                    std::to_string(arms.size()));
  }
  const KeyTable<RotorArm>& keys = armKeys();
  const std::string& deg = nameOfCustom(keys, KeyType::Number);
  const std::string& rad = nameOf(keys, &RotorArm::angle_rad);
  for (std::size_t i = 0; i < arms.size(); ++i) {
    YamlSection& a = arms[i];
    if (a.has(deg) == a.has(rad)) {
      a.fail(a.has(rad) ? rad : "", "expected exactly one of " + deg + " and " + rad +
                                        " (the arm's azimuth from +x toward +y)");
    }
    RotorArm arm;
    readKeys(a, arm, keys);
    a.finish();
    p.arms[i] = arm;
  }
}

void readRotors(YamlSection& vehicle, RotorParams& p) {
  YamlSection r = vehicle.section(sectionName(rotorKeys().path));
  readKeys(r, p, rotorKeys());
  try {
    (void)Mixer(p);  // a layout must be able to produce thrust, roll, pitch and yaw
  } catch (const std::invalid_argument& e) {
    const std::string& arms = nameOfCustom(rotorKeys(), KeyType::List);
    r.fail(r.has(arms) ? arms : nameOfCustom(rotorKeys(), KeyType::Text), e.what());
  }
  r.finish();
}

void readRotorFaults(YamlSection& vehicle, VehicleParams& v, const std::string& key) {
  v.faults.clear();
  const std::string& at = nameOf(faultKeys(), &RotorFault::at_s);
  for (YamlSection& f : vehicle.sections(key)) {
    RotorFault fault;
    readKeys(f, fault, faultKeys());
    for (std::size_t j = 0; j < v.faults.size(); ++j) {
      if (v.faults[j].rotor == fault.rotor && v.faults[j].at_s == fault.at_s) {
        f.fail(at, "rotor " + std::to_string(fault.rotor) + " already fails at " +
                       numberText(fault.at_s) + " s (" + key + "[" + std::to_string(j) +
                       "]); give each of its faults its own time");
      }
    }
    f.finish();
    v.faults.push_back(fault);
  }
}

void readVehicleSection(YamlSection& root, VehicleParams& v) {
  readSection(root, v, vehicleKeys());
}

void checkGroundClearance(YamlSection& root, const SimulationSetup& setup) {
  const GroundParams& g = setup.sim.ground;
  if (!g.enabled) return;
  const InitialState& i = setup.vehicles[0].initial;
  const PayloadParams& p = setup.payload;
  // Hinge below the CoM along -z_B; rod direction from its absolute angles (engine/RodAngles.hpp:
  // tan alpha = d_x / -d_z, tan beta = d_y / -d_z).
  const double hinge_z =
      i.p_W_m.z() - p.hinge_offset_m * std::cos(i.roll_rad) * std::cos(i.pitch_rad);
  const double ta = std::tan(i.alpha_rad), tb = std::tan(i.beta_rad);
  // The straight payload's length to the load (a slack cable starts at initial.load_distance_m).
  const double length_m = p.kind == PayloadKind::Cable && i.load_distance_m > 0
                              ? i.load_distance_m
                              : payloadLength_m(p);
  const double mass_z = hinge_z - length_m / std::sqrt(1 + ta * ta + tb * tb);
  const double vehicle_gap = i.p_W_m.z() - setup.vehicles[0].params.collision_radius_m - g.height_m;
  const double load_gap = mass_z - payloadCollisionRadius_m(p) - g.height_m;
  constexpr double kTolerance_m = 1e-9;
  if (vehicle_gap >= -kTolerance_m && load_gap >= -kTolerance_m) return;
  const bool vehicle = vehicle_gap < -kTolerance_m;
  const std::string message =
      "expected the " + std::string(vehicle ? "vehicle's" : "load's") +
      " contact sphere to start on or above " + pathOf(groundKeys(), &GroundParams::height_m) +
      " = " + numberText(g.height_m) + " m (it may rest on it), got its bottom at z = " +
      numberText(g.height_m + (vehicle ? vehicle_gap : load_gap)) + " m";
  YamlSection initial = vehicleScope(root).section(initialKeys().path);
  const std::string& position = nameOf(initialKeys(), &InitialState::p_W_m);
  if (initial.has(position)) initial.fail(position, message);
  root.section(groundKeys().path).fail(nameOf(groundKeys(), &GroundParams::height_m), message);
}

}  // namespace slungsim
