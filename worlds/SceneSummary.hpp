#pragma once
// What a renderer needs to draw a run from its telemetry alone (`slungsim render --from DIR`),
// written into summary.json as "scene": the geometry telemetry.csv does not carry (rod and arm
// lengths, hinge offset, bob radius), the rotor thrust coefficient and spin directions (rotor
// speed = spin * sqrt(f / k), for the blades), the reference's yaw (for the ghost), the
// controller label the HUD shows; the payload's kind, link count and straight length
// (payload_kind, payload_links, payload_length_m; cable_length_m for a cable) and, with a
// ground, its height and the vehicle's and the load's contact radii (ground_height_m,
// vehicle_contact_radius_m, load_contact_radius_m).

#include <nlohmann/json.hpp>
#include <string>

#include "worlds/Scenario.hpp"

namespace slungsim {

/// "sliding-mode" or "sliding-mode (paper)": the scenario's controller and preset.
std::string controllerLabel(const Scenario& scenario);

/// The "scene" object of summary.json.
nlohmann::ordered_json sceneSummary(const Scenario& scenario);

}  // namespace slungsim
