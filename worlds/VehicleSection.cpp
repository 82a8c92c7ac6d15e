#include "worlds/VehicleSection.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/Mixer.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {
namespace {

constexpr double kPi = 3.141592653589793;

RotorArm readArm(YamlSection& a) {
  RotorArm arm;
  if (a.has("angle_deg") == a.has("angle_rad")) {
    a.fail(a.has("angle_rad") ? "angle_rad" : "",
           "expected exactly one of angle_deg and angle_rad (the arm's azimuth from +x toward +y)");
  }
  arm.angle_rad = a.has("angle_deg")
                      ? a.number("angle_deg", 0.0, NumberRule::between(-360, 360)) * kPi / 180.0
                      : a.number("angle_rad", 0.0, NumberRule::between(-2 * kPi, 2 * kPi));
  if (!a.has("spin")) a.fail("", "expected key 'spin' (cw or ccw, seen from above)");
  arm.spin = a.text("spin", "", {"cw", "ccw"}) == "ccw" ? +1 : -1;
  arm.length_m = a.number("length_m", 0.0, NumberRule::positive(100));
  const Eigen::Vector3d axis = a.vector3("thrust_axis", Eigen::Vector3d::UnitZ());
  if (!(axis.norm() > 0) || !(axis.z() > 0)) {
    a.fail("thrust_axis",
           "expected a nonzero vector with a positive z component (body frame), got [" +
               numberText(axis.x()) + ", " + numberText(axis.y()) + ", " + numberText(axis.z()) +
               "]");
  }
  arm.thrust_axis_B = axis.normalized();
  a.finish();
  return arm;
}

void readRotors(YamlSection& s, RotorParams& p) {
  YamlSection r = s.section("rotors");
  p.arm_length_m = r.number("arm_length_m", p.arm_length_m, NumberRule::positive());
  p.max_thrust_N = r.number("max_thrust_N", p.max_thrust_N, NumberRule::positive());
  p.motor_time_constant_s =
      r.number("motor_time_constant_s", p.motor_time_constant_s, NumberRule::nonNegative());
  p.yaw_moment_per_thrust_m =
      r.number("yaw_moment_per_thrust_m", p.yaw_moment_per_thrust_m, NumberRule::positive());
  p.thrust_coefficient_N_s2 =
      r.number("thrust_coefficient_N_s2", p.thrust_coefficient_N_s2, NumberRule::positive());
  const std::string layout = r.text("layout", "plus", {"plus", "x"});
  p.arms = layout == "x" ? xLayout() : plusLayout();
  if (r.has("arms")) {
    if (r.has("layout")) r.fail("arms", "give either layout or arms, not both");
    std::vector<YamlSection> arms = r.sections("arms");
    if (arms.size() != p.arms.size()) {
      r.fail("arms", "expected a list of 4 rotors (the vehicle has four), got " +
                         std::to_string(arms.size()));
    }
    for (std::size_t i = 0; i < arms.size(); ++i) p.arms[i] = readArm(arms[i]);
  }
  try {
    (void)Mixer(p);  // a layout must be able to produce thrust, roll, pitch and yaw
  } catch (const std::invalid_argument& e) {
    r.fail(r.has("arms") ? "arms" : "layout", e.what());
  }
  r.finish();
}

}  // namespace

void readVehicleSection(YamlSection& root, VehicleParams& v) {
  YamlSection s = root.section("vehicle");
  v.mass_kg = s.number("mass_kg", v.mass_kg, NumberRule::positive());
  v.inertia_B_kgm2 = s.vector3("inertia_kgm2", v.inertia_B_kgm2, NumberRule::positive());
  v.collision_radius_m =
      s.number("collision_radius_m", v.collision_radius_m, NumberRule::positive(100));
  readRotors(s, v.rotors);
  s.finish();
}

void readGroundSection(YamlSection& root, GroundParams& g) {
  YamlSection s = root.section("ground");
  g.enabled = s.boolean("enabled", g.enabled);
  g.height_m = s.number("height_m", g.height_m);
  g.friction = s.number("friction", g.friction, NumberRule::nonNegative(10));
  g.restitution = s.number("restitution", g.restitution, NumberRule::between(0, 1));
  s.finish();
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
      " contact sphere to start on or above ground.height_m = " + numberText(g.height_m) +
      " m (it may rest on it), got its bottom at z = " +
      numberText(g.height_m + (vehicle ? vehicle_gap : load_gap)) + " m";
  YamlSection initial = root.section("initial");
  if (initial.has("position_m")) initial.fail("position_m", message);
  root.section("ground").fail("height_m", message);
}

}  // namespace slungsim
