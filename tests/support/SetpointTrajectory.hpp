#pragma once
// A constant position setpoint (zero velocity and acceleration feed-forward) for tests.

#include "controllers/Controller.hpp"

namespace slungsim::test {

class SetpointTrajectory final : public ReferenceTrajectory {
 public:
  SetpointTrajectory(double x_m, double z_m, double y_m = 0.0, double yaw_rad = 0.0) {
    reference_.p_W = {x_m, y_m, z_m};
    reference_.yaw_rad = yaw_rad;
  }
  Reference at(double) const override { return reference_; }

 private:
  Reference reference_;
};

}  // namespace slungsim::test
