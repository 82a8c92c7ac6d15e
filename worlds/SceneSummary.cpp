#include "worlds/SceneSummary.hpp"

#include "engine/Mixer.hpp"
#include "engine/VehicleModel.hpp"  // payloadCollisionRadius_m

namespace slungsim {

std::string controllerLabel(const Scenario& sc) {
  return sc.controller.name +
         (sc.controller.preset.empty() ? "" : " (" + sc.controller.preset + ")");
}

nlohmann::ordered_json sceneSummary(const Scenario& sc) {
  nlohmann::ordered_json spins = nlohmann::ordered_json::array();
  nlohmann::ordered_json hubs = nlohmann::ordered_json::array();
  for (const RotorGeometry& r : rotorGeometry(sc.setup.vehicles[0].params.rotors)) {
    spins.push_back(r.spin);
    hubs.push_back({r.position_B_m.x(), r.position_B_m.y(), r.position_B_m.z()});
  }
  const PayloadParams& payload = sc.setup.payload;
  nlohmann::ordered_json scene = {
      {"rod_length_m", sc.setup.payload.rod_length_m},
      {"arm_length_m", sc.setup.vehicles[0].params.rotors.arm_length_m},
      {"hinge_offset_m", sc.setup.payload.hinge_offset_m},
      {"bob_radius_m", sc.setup.payload.bob_radius_m},
      {"thrust_coefficient_N_s2", sc.setup.vehicles[0].params.rotors.thrust_coefficient_N_s2},
      {"rotor_spin_directions", spins},
      {"rotor_positions_B_m", hubs},
      {"reference_yaw_rad", sc.reference.yaw_rad},
      {"controller_label", controllerLabel(sc)}};
  // Added for payloads as data and the ground; a replay without them draws a rod and no ground.
  scene["payload_kind"] = payloadKindName(payload.kind);
  scene["payload_links"] = payloadLinkCount(payload);
  scene["payload_length_m"] = payloadLength_m(payload);
  if (payload.kind == PayloadKind::Cable) scene["cable_length_m"] = payload.cable.length_m;
  const GroundParams& ground = sc.setup.sim.ground;
  if (ground.enabled) {
    scene["ground_height_m"] = ground.height_m;
    scene["vehicle_contact_radius_m"] = sc.setup.vehicles[0].params.collision_radius_m;
    scene["load_contact_radius_m"] = payloadCollisionRadius_m(payload);
  }
  return scene;
}

}  // namespace slungsim
