#include "worlds/PayloadSection.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "engine/SlungPayload.hpp"
#include "worlds/ScenarioKeys.hpp"
#include "worlds/ScenarioText.hpp"

namespace slungsim {
namespace {

/// Why a key of another kind is not one of this kind's, named in the error so a cable world with
/// a rod_length_m is told which key it means.
std::string foreignHint(PayloadKind kind, const std::vector<std::string>& key_kinds) {
  const std::string name = payloadKindName(kind);
  const bool of_rod = ownedBy(key_kinds, "rod"), of_chain = ownedBy(key_kinds, "chain");
  if (kind == PayloadKind::Cable && of_chain) {
    return "the cable is one massless line: links and joint friction belong to kind chain";
  }
  if (kind != PayloadKind::Rod && of_rod) {
    return "the hinge, its stop and the rod belong to kind rod; a " + name +
           " swings freely in 3-D" + (kind == PayloadKind::Cable ? "; its length is length_m" : "");
  }
  if (kind == PayloadKind::Chain) return "elastic is a key of kind cable";
  return "the rod's length is rod_length_m; links belong to kind chain, elastic to kind cable";
}

/// The payload keys `kind` does not own are errors at their line. `--set payload.kind=X`
/// switches the kind: the file's keys of the kind it named are dropped (as `--set
/// controller.name` drops the file's gains); keys given with --set still must fit.
void rejectForeignKeys(YamlSection& s, const std::string& kind, PayloadKind payload_kind) {
  std::vector<std::pair<std::string, std::vector<std::string>>> owners;
  for (const auto& k : payloadKeys().keys) owners.emplace_back(k.name, k.kinds);
  for (const auto& k : uniformChainKeys().keys) owners.emplace_back(k.name, k.kinds);
  for (const auto& k : cableKeys().keys) owners.emplace_back(k.name, k.kinds);
  const bool switched = s.overridden(payloadKeys().keys.front().name);
  for (const std::string& key : s.keys()) {
    bool known = false, owned = false;
    std::vector<std::string> key_kinds;
    for (const auto& [name, kinds] : owners) {
      if (name != key) continue;
      known = true;
      owned = owned || ownedBy(kinds, kind);
      key_kinds.insert(key_kinds.end(), kinds.begin(), kinds.end());
    }
    if (!known || owned) continue;
    if (switched && !s.overridden(key)) {
      s.ignore(key);
      continue;
    }
    s.fail(key, "not a key of " + payloadKeys().kind_key + " " + kind + " (" +
                    foreignHint(payload_kind, key_kinds) + ")");
  }
}

}  // namespace

void readChain(YamlSection& s, PayloadParams& p, const std::string& key) {
  if (!s.written(key).empty()) {  // links: N, uniform, over length_m with line_mass_kg
    UniformChain u;
    readKeys(s, u, uniformChainKeys());
    if (!(u.line_mass_kg > 0) && !(u.link_mass_kg > 0) && u.links > 1) {
      s.fail(key, "a chain of " + std::to_string(u.links) +
                      " links needs mass in its links: give " +
                      nameOf(uniformChainKeys(), &UniformChain::line_mass_kg) +
                      " (spread along it) or " +
                      nameOf(uniformChainKeys(), &UniformChain::link_mass_kg) +
                      " (a point mass at each link's lower end)");
    }
    p.chain.assign(static_cast<std::size_t>(u.links),
                   {u.length_m / u.links, u.link_mass_kg, u.line_mass_kg / u.links});
    return;
  }
  // links: [{length_m, mass_kg, line_mass_kg}, ...], top to bottom
  std::vector<YamlSection> links = s.sections(key);
  if (links.empty() || static_cast<int>(links.size()) > SlungPayload::kMaxChainLinks) {
    s.fail(key, "expected a link count or a list of 1.." +
                    std::to_string(SlungPayload::kMaxChainLinks) + " links, got " +
                    std::to_string(links.size()));
  }
  p.chain.clear();
  for (std::size_t i = 0; i < links.size(); ++i) {
    YamlSection& l = links[i];
    ChainLink link;
    readKeys(l, link, chainLinkKeys());
    const bool last = i + 1 == links.size();
    if (!last && !(link.end_mass_kg + link.line_mass_kg > 0)) {
      const std::string& mass = nameOf(chainLinkKeys(), &ChainLink::end_mass_kg);
      l.fail(mass, "expected a link with mass (" + mass + " or " +
                       nameOf(chainLinkKeys(), &ChainLink::line_mass_kg) +
                       " > 0): only the last link may be massless, it carries the load");
    }
    l.finish();
    p.chain.push_back(link);
  }
}

void readElastic(YamlSection& s, CableParams& c) {
  YamlSection e = s.section(sectionName(elasticKeys().path));
  readKeys(e, c, elasticKeys());
  const std::string& damping = nameOf(elasticKeys(), &CableParams::damping_ratio);
  if (e.has(damping) && !(c.stiffness_EA_N > 0)) {
    e.fail(damping, "needs " + pathOf(elasticKeys(), &CableParams::stiffness_EA_N) +
                        " > 0 (the inextensible cable has no axial mode to damp)");
  }
  e.finish();
}

void readPayloadSection(YamlSection& root, PayloadParams& p) {
  YamlSection s = root.section(payloadKeys().path);
  readKeys(s, p, {"", {payloadKeys().keys.front()}});  // the kind decides which keys exist
  const std::string kind = payloadKindName(p.kind);
  rejectForeignKeys(s, kind, p.kind);
  if (p.kind != PayloadKind::Rod) p.alpha_limit_enabled = false;
  readKeys(s, p, payloadKeys(), kind);
  readKeys(s, p.cable, cableKeys(), kind);
  s.finish();
}

/// An elastic cable is integrated explicitly: its axial mode sqrt(k / m_reduced) must be
/// resolved by the physics step (omega dt <= 1; unstable beyond 2).
void checkCableStiffness(YamlSection& root, const SimulationSetup& setup) {
  const PayloadParams& p = setup.payload;
  if (p.kind != PayloadKind::Cable || !(p.cable.stiffness_EA_N > 0)) return;
  const double k = p.cable.stiffness_EA_N / p.cable.length_m;
  const double m_reduced = cableReducedMass_kg(p.mass_kg, setup.vehicles[0].params.mass_kg);
  const double omega_dt = std::sqrt(k / m_reduced) * setup.sim.rates.physicsPeriod_s();
  if (omega_dt <= 1.0) return;
  const std::string& stiffness = nameOf(elasticKeys(), &CableParams::stiffness_EA_N);
  root.section(payloadKeys().path)
      .section(sectionName(elasticKeys().path))
      .fail(stiffness,
            "expected an axial mode the physics step resolves (omega dt <= 1), got omega dt = " +
                numberText(omega_dt) + " at " + pathOf(rateKeys(), &RateParams::physics_rate_hz) +
                " = " + numberText(setup.sim.rates.physics_rate_hz) + " (omit " + stiffness +
                " for the inextensible line, or raise " +
                nameOf(rateKeys(), &RateParams::physics_rate_hz) + " to at least " +
                numberText(std::ceil(std::sqrt(k / m_reduced))) + ")");
}

}  // namespace slungsim
