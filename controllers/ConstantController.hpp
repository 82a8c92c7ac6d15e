#pragma once
// Open-loop controller for physics experiments: a fixed thrust and fixed body torques.
// thrust = hover_thrust_fraction * (M + m) g + extra_thrust_N.

#include "controllers/Controller.hpp"

namespace slungsim {

struct ConstantGains {
  double hover_thrust_fraction = 1.0;
  double extra_thrust_N = 0.0;
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();
};

class ConstantController final : public Controller {
 public:
  ConstantController(const PlantModel& plant, const ConstantGains& gains);
  Command update(const Observation&, const Reference&) override { return command_; }
  void reset() override {}
  std::string_view name() const override { return "constant"; }
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<ConstantController>(*this);
  }

 private:
  Command command_;
};

}  // namespace slungsim
