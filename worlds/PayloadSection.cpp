#include "worlds/PayloadSection.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "engine/SlungPayload.hpp"
#include "worlds/ScenarioText.hpp"

namespace slungsim {
namespace {

/// Keys of one kind that another kind does not have: named in the error, so a cable world with a
/// rod_length_m is told which key it means.
/// `--set payload.kind=X` switches the kind: the file's keys of the kind it named are dropped
/// (as `--set controller.name` drops the file's gains); keys given with --set still must fit.
void rejectForeignKeys(YamlSection& s, const std::string& kind,
                       const std::vector<std::string>& keys, const std::string& hint) {
  const bool switched = s.overridden("kind");
  for (const std::string& key : keys) {
    if (!s.has(key)) continue;
    if (switched && !s.overridden(key)) {
      s.ignore(key);
      continue;
    }
    s.fail(key, "not a key of payload.kind " + kind + " (" + hint + ")");
  }
}

void readChain(YamlSection& s, PayloadParams& p) {
  const double mass_limit = 1e6;
  if (!s.written("links").empty()) {  // links: N, uniform, over length_m with line_mass_kg
    const int n = s.integer("links", 5, 1, SlungPayload::kMaxChainLinks);
    const double length = s.number("length_m", 1.0, NumberRule::positive());
    const double line_mass = s.number("line_mass_kg", 0.0, NumberRule::nonNegative(mass_limit));
    const double bead_mass = s.number("link_mass_kg", 0.0, NumberRule::nonNegative(mass_limit));
    if (!(line_mass > 0) && !(bead_mass > 0) && n > 1) {
      s.fail("links", "a chain of " + std::to_string(n) +
                          " links needs mass in its links: give line_mass_kg (spread along it) "
                          "or link_mass_kg (a point mass at each link's lower end)");
    }
    p.chain.assign(static_cast<std::size_t>(n), {length / n, bead_mass, line_mass / n});
  } else {  // links: [{length_m, mass_kg, line_mass_kg}, ...], top to bottom
    std::vector<YamlSection> links = s.sections("links");
    if (links.empty() || static_cast<int>(links.size()) > SlungPayload::kMaxChainLinks) {
      s.fail("links", "expected a link count or a list of 1.." +
                          std::to_string(SlungPayload::kMaxChainLinks) + " links, got " +
                          std::to_string(links.size()));
    }
    p.chain.clear();
    for (std::size_t i = 0; i < links.size(); ++i) {
      YamlSection& l = links[i];
      ChainLink link;
      link.length_m = l.number("length_m", link.length_m, NumberRule::positive());
      link.end_mass_kg = l.number("mass_kg", 0.0, NumberRule::nonNegative(mass_limit));
      link.line_mass_kg = l.number("line_mass_kg", 0.0, NumberRule::nonNegative(mass_limit));
      const bool last = i + 1 == links.size();
      if (!last && !(link.end_mass_kg + link.line_mass_kg > 0)) {
        l.fail("mass_kg",
               "expected a link with mass (mass_kg or line_mass_kg > 0): only the "
               "last link may be massless, it carries the load");
      }
      l.finish();
      p.chain.push_back(link);
    }
  }
}

void readCable(YamlSection& s, PayloadParams& p) {
  p.cable.length_m = s.number("length_m", p.cable.length_m, NumberRule::positive());
  YamlSection e = s.section("elastic");
  p.cable.stiffness_EA_N =
      e.number("stiffness_EA_N", p.cable.stiffness_EA_N, NumberRule::nonNegative(1e12));
  p.cable.damping_ratio =
      e.number("damping_ratio", p.cable.damping_ratio, NumberRule::nonNegative(100.0));
  if (e.has("damping_ratio") && !(p.cable.stiffness_EA_N > 0)) {
    e.fail("damping_ratio",
           "needs payload.elastic.stiffness_EA_N > 0 (the inextensible cable "
           "has no axial mode to damp)");
  }
  e.finish();
}

}  // namespace

void readPayloadSection(YamlSection& root, PayloadParams& p) {
  YamlSection s = root.section("payload");
  const std::string kind = s.text("kind", "rod", {"rod", "chain", "cable"});
  p.kind = kind == "chain"   ? PayloadKind::Chain
           : kind == "cable" ? PayloadKind::Cable
                             : PayloadKind::Rod;
  p.mass_kg = s.number("mass_kg", p.mass_kg, NumberRule::positive());
  p.bob_radius_m = s.number("bob_radius_m", p.bob_radius_m, NumberRule::nonNegative());
  p.hinge_offset_m = s.number("hinge_offset_m", p.hinge_offset_m, NumberRule::nonNegative());
  const std::vector<std::string> rod_keys = {"rod_length_m", "rod_mass_kg", "beta_enabled",
                                             "alpha_limit"};
  if (p.kind != PayloadKind::Rod) {
    rejectForeignKeys(s, kind, rod_keys,
                      "the hinge, its stop and the rod belong to kind rod; a " + kind +
                          " swings freely in 3-D" +
                          (p.kind == PayloadKind::Cable ? "; its length is length_m" : ""));
    p.alpha_limit_enabled = false;
  }
  if (p.kind == PayloadKind::Chain) {
    rejectForeignKeys(s, kind, {"elastic"}, "elastic is a key of kind cable");
    p.bearing_friction_Nm_s =
        s.number("bearing_friction_Nm_s", p.bearing_friction_Nm_s, NumberRule::nonNegative());
    readChain(s, p);
  } else if (p.kind == PayloadKind::Cable) {
    rejectForeignKeys(s, kind, {"links", "line_mass_kg", "link_mass_kg", "bearing_friction_Nm_s"},
                      "the cable is one massless line: links and joint friction belong to kind "
                      "chain");
    readCable(s, p);
  } else {
    rejectForeignKeys(s, kind, {"links", "length_m", "line_mass_kg", "link_mass_kg", "elastic"},
                      "the rod's length is rod_length_m; links belong to kind chain, elastic to "
                      "kind cable");
    p.rod_length_m = s.number("rod_length_m", p.rod_length_m, NumberRule::positive());
    p.rod_mass_kg = s.number("rod_mass_kg", p.rod_mass_kg, NumberRule::nonNegative());
    p.beta_enabled = s.boolean("beta_enabled", p.beta_enabled);
    p.bearing_friction_Nm_s =
        s.number("bearing_friction_Nm_s", p.bearing_friction_Nm_s, NumberRule::nonNegative());
    YamlSection lim = s.section("alpha_limit");
    p.alpha_limit_enabled = lim.boolean("enabled", p.alpha_limit_enabled);
    p.alpha_limit_rad = lim.number("angle_rad", p.alpha_limit_rad,
                                   {0.0, M_PI, /*lo_open=*/true, /*hi_open=*/false});
    p.alpha_limit_fatal = lim.boolean("fatal", p.alpha_limit_fatal);
    lim.finish();
  }
  s.finish();
}

/// An elastic cable is integrated explicitly: its axial mode sqrt(k / m_reduced) must be
/// resolved by the physics step (omega dt <= 1; unstable beyond 2).
void checkCableStiffness(YamlSection& root, const SimulationSetup& setup) {
  const PayloadParams& p = setup.payload;
  if (p.kind != PayloadKind::Cable || !(p.cable.stiffness_EA_N > 0)) return;
  const double k = p.cable.stiffness_EA_N / p.cable.length_m;
  const double m_reduced =
      p.mass_kg * setup.vehicles[0].params.mass_kg / (p.mass_kg + setup.vehicles[0].params.mass_kg);
  const double omega_dt = std::sqrt(k / m_reduced) * setup.sim.rates.physicsPeriod_s();
  if (omega_dt <= 1.0) return;
  root.section("payload").section("elastic").fail(
      "stiffness_EA_N",
      "expected an axial mode the physics step resolves (omega dt <= 1), got omega dt = " +
          numberText(omega_dt) +
          " at rates.physics_hz = " + numberText(setup.sim.rates.physics_rate_hz) +
          " (omit stiffness_EA_N for the "
          "inextensible line, or raise physics_hz to at least " +
          numberText(std::ceil(std::sqrt(k / m_reduced))) + ")");
}

}  // namespace slungsim
