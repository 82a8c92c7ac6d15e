// The key tables of `wind` (mean, gusts, turbulence, shear) and `drag`.
#include "worlds/ScenarioKeys.hpp"

#include "worlds/AeroSection.hpp"
#include "worlds/ScenarioKeyRows.hpp"

namespace slungsim {

using namespace scenario_keys;  // the private helpers of Scenario*Keys.cpp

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
      {enumKey<ShearParams>("kind", &ShearParams::kind, kShearKindNames,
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

}  // namespace slungsim
