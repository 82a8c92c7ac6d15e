// The key tables of `payload`: every kind's keys, the alpha limit, the chain's links, the cable.
#include "worlds/ScenarioKeys.hpp"

#include "engine/SlungPayload.hpp"
#include "worlds/PayloadSection.hpp"
#include "worlds/ScenarioKeyRows.hpp"

namespace slungsim {

using namespace scenario_keys;  // the private helpers of Scenario*Keys.cpp

const KeyTable<PayloadParams>& payloadKeys() {
  static const KeyTable<PayloadParams> t{
      "payload",
      {enumKey<PayloadParams>(
           "kind", &PayloadParams::kind, kPayloadKindNames,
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

}  // namespace slungsim
