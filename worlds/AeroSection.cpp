#include "worlds/AeroSection.hpp"

#include <stdexcept>

#include "worlds/ScenarioKeys.hpp"

namespace slungsim {

void readMeanWind(YamlSection& s, WindParams& w) {
  YamlSection mean = readSection(s, w.mean, meanWindKeys());
  const std::string& velocity = nameOf(meanWindKeys(), &MeanWindParams::velocity_W_m_s);
  const std::string& speed = nameOf(meanWindKeys(), &MeanWindParams::speed_m_s);
  if (mean.has(velocity) && mean.has(speed)) {
    mean.fail(speed, "give either " + velocity + " or " + speed + " with " +
                         nameOf(meanWindKeys(), &MeanWindParams::from_azimuth_deg) + ", not both");
  }
}

void readGusts(YamlSection& s, WindParams& w, const std::string& key) {
  w.gusts.clear();
  const std::string& duration = nameOf(gustKeys(), &GustParams::duration_s);
  const std::string& length = nameOf(gustKeys(), &GustParams::length_m);
  for (YamlSection& g : s.sections(key)) {
    GustParams gust;
    readKeys(g, gust, gustKeys());
    if (!(gust.duration_s > 0) && !(gust.length_m > 0)) {
      g.fail(duration, "a gust needs " + duration + " > 0 or " + length + " > 0");
    }
    if (gust.duration_s > 0 && gust.length_m > 0) {
      g.fail(length, "give either " + duration + " or " + length + ", not both");
    }
    g.finish();
    w.gusts.push_back(gust);
  }
}

void readTurbulence(YamlSection& s, WindParams& w) {
  const KeyTable<DrydenParams>& keys = turbulenceKeys();
  YamlSection t = s.section(sectionName(keys.path));
  DrydenParams& d = w.turbulence;
  readKeys(t, d, keys);
  if (!d.scale_length_m.isZero(0.0) && !(d.scale_length_m.array() > 0.0).all()) {
    t.fail(nameOf(keys, &DrydenParams::scale_length_m),
           "expected all three zero (MIL-HDBK-1797 lengths) or all > 0");
  }
  const std::string& w20 = nameOf(keys, &DrydenParams::wind20ft_m_s);
  const std::string& sigma = nameOf(keys, &DrydenParams::sigma_m_s);
  if (t.has(w20) && t.has(sigma)) {
    t.fail(sigma, "give either " + w20 + " (MIL-HDBK-1797) or " + sigma + ", not both");
  }
  t.finish();
}

void readShear(YamlSection& s, WindParams& w) {
  const KeyTable<ShearParams>& keys = shearKeys();
  YamlSection sh = s.section(sectionName(keys.path));
  readKeys(sh, w.shear, keys);
  const std::string& roughness = nameOf(keys, &ShearParams::roughness_length_m);
  const std::string& reference = nameOf(keys, &ShearParams::reference_height_m);
  if (w.shear.kind == ShearKind::Logarithmic &&
      !(w.shear.roughness_length_m < w.shear.reference_height_m)) {
    sh.fail(sh.has(roughness) ? roughness : reference,
            "expected " + roughness + " < " + reference + ", got " +
                numberText(w.shear.roughness_length_m) + " m and " +
                numberText(w.shear.reference_height_m) + " m");
  }
  sh.finish();
}

void readAeroSections(YamlSection& root, AeroParams& aero) {
  YamlSection wind = readSection(root, aero.wind, windKeys());
  try {
    aero.wind.validate();
  } catch (const std::invalid_argument& e) {
    wind.fail("", e.what());
  }
  YamlSection drag = readSection(root, aero.drag, dragKeys());
  try {
    aero.drag.validate();
  } catch (const std::invalid_argument& e) {
    drag.fail("", e.what());
  }
}

}  // namespace slungsim
