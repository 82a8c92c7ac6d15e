#include "worlds/AeroSection.hpp"

#include <stdexcept>

namespace slungsim {
namespace {

// Air speeds beyond this are not a wind this model describes (and overflow the turbulence axes).
constexpr double kMaxWind_m_s = 1000.0;
constexpr double kMaxTime_s = 1e7;

void readMeanWind(YamlSection& s, WindParams& w) {
  YamlSection mean = s.section("mean");
  w.mean.velocity_W_m_s =
      mean.vector3("velocity_m_s", w.mean.velocity_W_m_s, NumberRule::any(kMaxWind_m_s));
  w.mean.speed_m_s =
      mean.number("speed_m_s", w.mean.speed_m_s, NumberRule::nonNegative(kMaxWind_m_s));
  w.mean.from_azimuth_deg =
      mean.number("from_azimuth_deg", w.mean.from_azimuth_deg, NumberRule::between(-360, 360));
  if (mean.has("velocity_m_s") && mean.has("speed_m_s")) {
    mean.fail("speed_m_s", "give either velocity_m_s or speed_m_s with from_azimuth_deg, not both");
  }
  mean.finish();
}

void readGusts(YamlSection& s, WindParams& w) {
  w.gusts.clear();
  for (YamlSection& g : s.sections("gusts")) {
    GustParams gust;
    const std::string shape = g.text("shape", "ramp_hold", {"ramp_hold", "return_to_zero"});
    gust.shape = *gustShapeFromString(shape);
    gust.onset_s = g.number("onset_s", 0.0, NumberRule::nonNegative(kMaxTime_s));
    gust.duration_s = g.number("duration_s", 0.0, NumberRule::nonNegative(kMaxTime_s));
    gust.length_m = g.number("length_m", 0.0, NumberRule::nonNegative());
    gust.reference_airspeed_m_s = g.number("reference_airspeed_m_s", gust.reference_airspeed_m_s,
                                           NumberRule::positive(kMaxWind_m_s));
    gust.amplitude_W_m_s =
        g.vector3("amplitude_m_s", gust.amplitude_W_m_s, NumberRule::any(kMaxWind_m_s));
    if (!(gust.duration_s > 0) && !(gust.length_m > 0)) {
      g.fail("duration_s", "a gust needs duration_s > 0 or length_m > 0");
    }
    if (gust.duration_s > 0 && gust.length_m > 0) {
      g.fail("length_m", "give either duration_s or length_m, not both");
    }
    g.finish();
    w.gusts.push_back(gust);
  }
}

void readTurbulence(YamlSection& s, WindParams& w) {
  YamlSection t = s.section("turbulence");
  DrydenParams& d = w.turbulence;
  d.wind20ft_m_s = t.number("wind20ft_m_s", d.wind20ft_m_s, NumberRule::nonNegative(kMaxWind_m_s));
  d.altitude_m = t.number("altitude_m", d.altitude_m, NumberRule::positive());
  d.sigma_m_s = t.vector3("sigma_m_s", d.sigma_m_s, NumberRule::nonNegative(kMaxWind_m_s));
  d.scale_length_m = t.vector3("scale_length_m", d.scale_length_m, NumberRule::nonNegative());
  if (!d.scale_length_m.isZero(0.0) && !(d.scale_length_m.array() > 0.0).all()) {
    t.fail("scale_length_m", "expected all three zero (MIL-HDBK-1797 lengths) or all > 0");
  }
  d.airspeed_m_s = t.number("airspeed_m_s", d.airspeed_m_s, NumberRule::nonNegative(kMaxWind_m_s));
  d.min_airspeed_m_s =
      t.number("min_airspeed_m_s", d.min_airspeed_m_s, NumberRule::positive(kMaxWind_m_s));
  if (t.has("wind20ft_m_s") && t.has("sigma_m_s")) {
    t.fail("sigma_m_s", "give either wind20ft_m_s (MIL-HDBK-1797) or sigma_m_s, not both");
  }
  t.finish();
}

void readShear(YamlSection& s, WindParams& w) {
  YamlSection sh = s.section("shear");
  const std::string kind = sh.text("kind", "none", {"none", "power_law", "logarithmic"});
  w.shear.kind = *shearKindFromString(kind);
  w.shear.exponent = sh.number("exponent", w.shear.exponent, NumberRule::nonNegative(10));
  w.shear.reference_height_m =
      sh.number("reference_height_m", w.shear.reference_height_m, NumberRule::positive());
  w.shear.roughness_length_m =
      sh.number("roughness_length_m", w.shear.roughness_length_m, NumberRule::positive());
  if (w.shear.kind == ShearKind::Logarithmic &&
      !(w.shear.roughness_length_m < w.shear.reference_height_m)) {
    sh.fail(sh.has("roughness_length_m") ? "roughness_length_m" : "reference_height_m",
            "expected roughness_length_m < reference_height_m, got " +
                numberText(w.shear.roughness_length_m) + " m and " +
                numberText(w.shear.reference_height_m) + " m");
  }
  sh.finish();
}

void readWind(YamlSection& root, WindParams& w) {
  YamlSection s = root.section("wind");
  readMeanWind(s, w);
  readGusts(s, w);
  readTurbulence(s, w);
  readShear(s, w);
  s.finish();
  try {
    w.validate();
  } catch (const std::invalid_argument& e) {
    s.fail("", e.what());
  }
}

void readDrag(YamlSection& root, DragParams& d) {
  YamlSection s = root.section("drag");
  d.air_density_kg_m3 = s.number("air_density_kg_m3", d.air_density_kg_m3, NumberRule::positive());
  d.vehicle_cd_area_B_m2 =
      s.vector3("vehicle_cd_area_m2", d.vehicle_cd_area_B_m2, NumberRule::nonNegative());
  d.mass_cd = s.number("mass_cd", d.mass_cd, NumberRule::nonNegative());
  d.mass_diameter_m = s.number("mass_diameter_m", d.mass_diameter_m, NumberRule::nonNegative());
  d.rod_cd = s.number("rod_cd", d.rod_cd, NumberRule::nonNegative());
  d.rod_diameter_m = s.number("rod_diameter_m", d.rod_diameter_m, NumberRule::nonNegative());
  d.rotor_drag_coefficients_B_N_s_m =
      s.vector3("rotor_drag_N_s_m", d.rotor_drag_coefficients_B_N_s_m, NumberRule::nonNegative());
  s.finish();
  try {
    d.validate();
  } catch (const std::invalid_argument& e) {
    s.fail("", e.what());
  }
}

}  // namespace

void readAeroSections(YamlSection& root, AeroParams& aero) {
  readWind(root, aero.wind);
  readDrag(root, aero.drag);
}

}  // namespace slungsim
