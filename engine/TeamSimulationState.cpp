// The team's plant model from its setup, and its state taken and restored
// (engine/TeamSimulation.hpp).
#include <Eigen/Dense>
#include <stdexcept>
#include <string>

#include "engine/TeamSimulation.hpp"

namespace slungsim {

TeamPlantModel teamPlantModel(const TeamSetup& setup) {
  const TeamBodyParams& b = setup.bodies;
  const std::size_t n = b.vehicles.size();
  const double g = setup.sim.gravity_m_s2;
  // the least-norm tensions of plumb lines holding the level payload still
  Eigen::MatrixXd A(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    A.col(static_cast<Eigen::Index>(i)) << 1.0, b.lines[i].point_P_m.x(), b.lines[i].point_P_m.y();
  }
  const Eigen::VectorXd share_N =
      A.completeOrthogonalDecomposition().solve(Eigen::Vector3d(b.payload.mass_kg * g, 0, 0));
  TeamPlantModel plant;
  plant.payload_mass_kg = b.payload.mass_kg;
  plant.payload_inertia_P_kgm2 = b.payload.inertia_P_kgm2.asDiagonal();
  plant.gravity_m_s2 = g;
  plant.control_period_s = setup.sim.rates.control_period_ticks / setup.sim.rates.physics_rate_hz;
  for (std::size_t i = 0; i < n; ++i) {
    const VehicleParams& v = b.vehicles[i];
    const Mixer mixer(v.rotors);
    PlantModel p;
    p.vehicle_mass_kg = v.mass_kg;
    p.payload_mass_kg = share_N[static_cast<Eigen::Index>(i)] / g;
    p.rod_length_m = b.lines[i].line.length_m;
    p.inertia_B_kgm2 = v.inertia_B_kgm2;
    p.gravity_m_s2 = g;
    p.arm_length_m = v.rotors.arm_length_m;
    p.max_rotor_thrust_N = v.rotors.max_thrust_N;
    p.max_thrust_N = mixer.maxThrust_N();
    p.torque_arm_B_m = mixer.torqueArm_B_m();
    p.max_torque_B_Nm = mixer.maxTorque_B_Nm();
    p.control_period_s = plant.control_period_s;
    plant.vehicles.push_back(p);
    plant.attachment_P_m.push_back(b.lines[i].point_P_m);
    plant.line_length_m.push_back(b.lines[i].line.length_m);
    plant.hinge_offset_m.push_back(-b.lines[i].point_B_m.z());
  }
  return plant;
}

TeamState TeamSimulation::state() const {
  std::unique_ptr<TeamController> law = controller_->clone();
  if (!law) {
    throw std::logic_error("team law '" + std::string(controller_->name()) +
                           "' cannot be copied: its state cannot be taken");
  }
  TeamState s;
  s.bodies = model_->state();
  for (const VehicleRuntime& v : vehicles_) {
    s.vehicles.push_back({v.held, v.rotor_command_N, v.rotor_force_N, v.first_command});
  }
  s.controller = std::move(law);
  s.tick = tick_;
  s.result = result_;
  s.finished = finished_;
  s.metrics = metrics_;
  s.line_taut = taut_;
  s.error_sq_sum = error_sq_sum_;
  s.tilt_sq_sum = tilt_sq_sum_;
  s.tracked = tracked_;
  return s;
}

void TeamSimulation::setState(const TeamState& s) {
  if (s.vehicles.size() != vehicles_.size() || s.line_taut.size() != taut_.size() ||
      !s.controller) {
    throw std::invalid_argument("team state: it has " + std::to_string(s.vehicles.size()) +
                                " vehicles" + (s.controller ? "" : " and no team law") +
                                "; this team has " + std::to_string(vehicles_.size()));
  }
  model_->setState(s.bodies);  // checks the coordinate counts
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    VehicleRuntime& v = vehicles_[i];
    v.held = s.vehicles[i].held;
    v.rotor_command_N = s.vehicles[i].rotor_command_N;
    v.rotor_force_N = s.vehicles[i].rotor_force_N;
    v.first_command = s.vehicles[i].first_command;
  }
  controller_ = s.controller->clone();
  tick_ = s.tick;
  result_ = s.result;
  finished_ = s.finished;
  metrics_ = s.metrics;
  taut_ = s.line_taut;
  error_sq_sum_ = s.error_sq_sum;
  tilt_sq_sum_ = s.tilt_sq_sum;
  tracked_ = s.tracked;
}

}  // namespace slungsim
