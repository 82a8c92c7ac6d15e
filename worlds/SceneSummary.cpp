#include "worlds/SceneSummary.hpp"

#include "engine/Mixer.hpp"

namespace slungsim {

std::string controllerLabel(const Scenario& sc) {
  return sc.controller.name +
         (sc.controller.preset.empty() ? "" : " (" + sc.controller.preset + ")");
}

nlohmann::ordered_json sceneSummary(const Scenario& sc) {
  nlohmann::ordered_json spins = nlohmann::ordered_json::array();
  nlohmann::ordered_json hubs = nlohmann::ordered_json::array();
  for (const RotorGeometry& r : rotorGeometry(sc.setup.vehicle.rotors)) {
    spins.push_back(r.spin);
    hubs.push_back({r.position_B_m.x(), r.position_B_m.y(), r.position_B_m.z()});
  }
  return {{"rod_length_m", sc.setup.payload.rod_length_m},
          {"arm_length_m", sc.setup.vehicle.rotors.arm_length_m},
          {"hinge_offset_m", sc.setup.payload.hinge_offset_m},
          {"bob_radius_m", sc.setup.payload.bob_radius_m},
          {"thrust_coefficient_N_s2", sc.setup.vehicle.rotors.thrust_coefficient_N_s2},
          {"rotor_spin_directions", spins},
          {"rotor_positions_B_m", hubs},
          {"reference_yaw_rad", sc.reference.yaw_rad},
          {"controller_label", controllerLabel(sc)}};
}

}  // namespace slungsim
