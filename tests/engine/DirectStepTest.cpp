// A multibody without ground and constraints (a chain, a rod without its stop) is stepped
// directly (VehicleModel::Bullet::stepDirect), not through btMultiBodyDynamicsWorld. The world
// path is still taken with a ground: one far below, which nothing ever touches, gives the
// world's step of the same multibody. The two must agree bit for bit (even the sign of zero),
// every step, under rotor forces, point forces on every body and joint friction.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "MultibodyStateFlat.hpp"
#include "engine/ForceField.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {
namespace {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// Every generalised coordinate and rate, bit for bit; names the first that differs.
::testing::AssertionResult sameState(const MultibodyState& a, const MultibodyState& b) {
  const std::vector<double> x = testing::flattenState(a), y = testing::flattenState(b);
  if (x.size() != y.size()) return ::testing::AssertionFailure() << "different sizes";
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!sameBits(x[i], y[i])) {
      return ::testing::AssertionFailure() << "variable " << i << ": " << x[i] << " vs " << y[i]
                                           << " (diff " << x[i] - y[i] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

PayloadParams chain(int links) {
  PayloadParams p;
  p.kind = PayloadKind::Chain;
  p.mass_kg = 0.1;
  p.alpha_limit_enabled = false;
  p.bearing_friction_Nm_s = 1e-9;
  p.chain.assign(static_cast<std::size_t>(links), {3.0 / links, 0.0, 0.03 / links});
  return p;
}

PayloadParams freeRod(bool beta) {
  PayloadParams p;
  p.alpha_limit_enabled = false;
  p.beta_enabled = beta;
  p.rod_mass_kg = 0.02;
  p.bearing_friction_Nm_s = 1e-5;
  return p;
}

/// Steps the payload through both paths for 3 s under changing forces; every state must agree.
void expectDirectEqualsWorld(const PayloadParams& payload) {
  const VehicleParams vehicle;
  const double g = 9.81, dt = 1e-3;
  GroundParams far_ground;  // the world path: with a ground, which is 1000 km below
  far_ground.enabled = true;
  far_ground.height_m = -1e6;
  VehicleModel direct(vehicle, payload, g, dt), world(vehicle, payload, g, dt, far_ground);
  InitialState initial;
  initial.p_W_m = {3, 0, 0};
  initial.v_W_m_s = {1, -0.5, 0.2};
  initial.w_B_rad_s = {0.3, -0.2, 0.1};
  initial.pitch_rad = 0.1;
  initial.roll_rad = -0.05;
  initial.alpha_rad = 0.3;
  initial.alpha_rate_rad_s = -0.4;
  if (payload.kind == PayloadKind::Rod && payload.beta_enabled) initial.beta_rad = 0.2;
  direct.setInitialState(initial);
  world.setInitialState(initial);
  ASSERT_TRUE(sameState(direct.state(), world.state()));
  const double hover = (vehicle.mass_kg + payloadMass_kg(payload)) * g / 4;
  const int links = payloadLinkCount(payload);
  for (int tick = 0; tick < 3000; ++tick) {
    const double t = tick * dt;
    const std::array<double, 4> rotors{hover * (1 + 0.1 * std::sin(3 * t)), hover,
                                       hover * (1 + 0.05 * std::cos(5 * t)), hover};
    for (VehicleModel* m : {&direct, &world}) {
      const BodyKinematics& k = m->kinematics();
      std::vector<PointForce> forces;
      forces.push_back({vehicleBody(0), k.vehicles.front().p_W + Eigen::Vector3d(0.01, 0, 0),
                        Eigen::Vector3d(0.02 * std::sin(t), 0.01, 0)});
      for (int i = 0; i < links; ++i) {
        forces.push_back({linkBody(i), k.links[i].p_mid_W,
                          Eigen::Vector3d(0.001 * std::cos(t + i), 0.002, -0.001)});
      }
      m->applyRotorForces(rotors);
      m->applyPointForces(forces);
      m->step();
    }
    ASSERT_TRUE(sameState(direct.state(), world.state())) << "after tick " << tick + 1;
  }
  // It moved: the chain swung and the vehicle flew.
  EXPECT_GT((direct.kinematics().vehicles.front().p_W - Eigen::Vector3d(3, 0, 0)).norm(), 0.5);
}

TEST(DirectStep, ChainOfTenLinksEqualsTheWorldsStepBitForBit) {
  expectDirectEqualsWorld(chain(10));
}

TEST(DirectStep, ChainOfOneAndTwoLinksEqualsTheWorldsStepBitForBit) {
  expectDirectEqualsWorld(chain(1));
  expectDirectEqualsWorld(chain(2));
}

TEST(DirectStep, RodWithoutItsStopEqualsTheWorldsStepBitForBit) {
  expectDirectEqualsWorld(freeRod(false));
  expectDirectEqualsWorld(freeRod(true));
}

TEST(DirectStep, SetStateContinuesTheDirectStepExactly) {
  // GIVEN a chain stepped directly, its state taken half way and restored in a fresh model
  const VehicleParams vehicle;
  const PayloadParams payload = chain(5);
  VehicleModel a(vehicle, payload, 9.81, 1e-3), b(vehicle, payload, 9.81, 1e-3);
  InitialState initial;
  initial.alpha_rad = 0.4;
  a.setInitialState(initial);
  b.setInitialState(initial);
  const double hover = (vehicle.mass_kg + payloadMass_kg(payload)) * 9.81 / 4;
  for (int tick = 0; tick < 500; ++tick) {
    a.applyRotorForces({hover, hover, hover, hover});
    a.step();
  }
  b.setState(a.state());
  // THEN both continue identically
  for (int tick = 0; tick < 500; ++tick) {
    for (VehicleModel* m : {&a, &b}) {
      m->applyRotorForces({hover, 1.01 * hover, hover, hover});
      m->step();
    }
  }
  EXPECT_TRUE(sameState(a.state(), b.state()));
}

}  // namespace
}  // namespace slungsim
