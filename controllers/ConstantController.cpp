#include "controllers/ConstantController.hpp"

#include "controllers/ControllerRegistry.hpp"

namespace slungsim {

ConstantController::ConstantController(const PlantModel& plant, const ConstantGains& gains) {
  command_.thrust_N = gains.hover_thrust_fraction * plant.totalMass_kg() * plant.gravity_m_s2 +
                      gains.extra_thrust_N;
  command_.torque_B_Nm = gains.torque_B_Nm;
}

void registerConstantController(ControllerRegistry& registry) {
  ControllerEntry entry;
  entry.name = "constant";
  entry.description =
      "open loop: thrust = hover_thrust_fraction (M+m) g + extra_thrust_N, fixed torques";
  entry.gains = {
      {"hover_thrust_fraction", 1.0, "multiple of the hover thrust (M+m) g"},
      {"extra_thrust_N", 0.0, "added thrust"},
      {"torque_roll_Nm", 0.0, "body x torque"},
      {"torque_pitch_Nm", 0.0, "body y torque"},
      {"torque_yaw_Nm", 0.0, "body z torque"},
  };
  entry.presets["off"] = {{"hover_thrust_fraction", 0.0}};
  entry.make = [](const PlantModel& plant, const GainValues& v) -> std::unique_ptr<Controller> {
    ConstantGains g;
    g.hover_thrust_fraction = v.at("hover_thrust_fraction");
    g.extra_thrust_N = v.at("extra_thrust_N");
    g.torque_B_Nm = {v.at("torque_roll_Nm"), v.at("torque_pitch_Nm"), v.at("torque_yaw_Nm")};
    return std::make_unique<ConstantController>(plant, g);
  };
  registry.add(std::move(entry));
}

}  // namespace slungsim
