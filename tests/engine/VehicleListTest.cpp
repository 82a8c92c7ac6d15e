// Vehicles as an indexed list (SimulationSetup::vehicles, the body table, per-vehicle state) and
// the layout's authority that controllers read instead of assuming 4 f_max and the "+" arm.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "SimulationTestSupport.hpp"
#include "controllers/ConstantController.hpp"
#include "engine/Mixer.hpp"
#include "engine/Simulation.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {
namespace {

using testing::HoldStill;

// Closed forms of the effectiveness matrix (engine/Mixer.hpp): "+" with arm d, rotor force f:
// roll and pitch each get one rotor on its arm (d f), yaw two rotors of one spin (2 k f); the
// "x" has every rotor at d sin 45 deg from both axes, two of them pushing each way (2 d sin 45).
TEST(LayoutAuthority, PlusLayoutMatchesItsClosedForm) {
  RotorParams rotors;  // Table 1: d = 0.16 m, 4 N, k = 0.016 m
  const Mixer mixer(rotors);
  EXPECT_EQ(mixer.maxThrust_N(), 4 * 4.0);
  EXPECT_EQ(mixer.torqueArm_B_m(), Eigen::Vector3d(0.16, 0.16, 2 * 0.016));
  EXPECT_EQ(mixer.maxTorque_B_Nm(), Eigen::Vector3d(4.0 * 0.16, 4.0 * 0.16, 4.0 * 2 * 0.016));
}

TEST(LayoutAuthority, XLayoutHasTheLongerLeverOfTwoRotors) {
  RotorParams rotors;
  rotors.arms = xLayout();
  const Mixer mixer(rotors);
  const double lever = 2 * 0.16 * std::sin(M_PI / 4);
  // The arms' sin/cos of odd multiples of 45 deg differ from sqrt(1/2) by an ulp or so.
  EXPECT_NEAR(mixer.torqueArm_B_m().x(), lever, 1e-15);
  EXPECT_NEAR(mixer.torqueArm_B_m().y(), lever, 1e-15);
  EXPECT_NEAR(mixer.torqueArm_B_m().z(), 2 * 0.016, 1e-17);
  EXPECT_EQ(mixer.maxThrust_N(), 16.0);
}

TEST(LayoutAuthority, ATiltedRotorLosesCollective) {
  RotorParams rotors;
  const double tilt = 0.2;
  rotors.arms[3].thrust_axis_B = Eigen::Vector3d(std::sin(tilt), 0, std::cos(tilt));
  const Mixer mixer(rotors);
  EXPECT_NEAR(mixer.maxThrust_N(), 4.0 * (3 + std::cos(tilt)), 1e-14);
}

// The authority a controller gets is the mixer's: every saturated command the mixer can realise
// at its edge, and the plant model carries exactly those limits.
TEST(LayoutAuthority, PlantModelCarriesTheLayoutsLimits) {
  SimulationSetup setup;
  setup.vehicles[0].params.rotors.arms = xLayout();
  const PlantModel plant = plantModelFor(setup);
  const Mixer mixer(setup.vehicles[0].params.rotors);
  EXPECT_EQ(plant.max_thrust_N, mixer.maxThrust_N());
  EXPECT_EQ(plant.torque_arm_B_m, mixer.torqueArm_B_m());
  EXPECT_EQ(plant.max_torque_B_Nm, mixer.maxTorque_B_Nm());
  // At half collective the mixer realises each axis' limit torque exactly.
  for (int axis = 0; axis < 3; ++axis) {
    Command c;
    c.thrust_N = 0.5 * plant.max_thrust_N;
    c.torque_B_Nm[axis] = plant.max_torque_B_Nm[axis];
    const Command realised = mixer.wrench(mixer.rotorForces_N(c));
    EXPECT_NEAR(realised.torque_B_Nm[axis], c.torque_B_Nm[axis], 1e-12) << "axis " << axis;
    EXPECT_NEAR(realised.thrust_N, c.thrust_N, 1e-12) << "axis " << axis;
  }
}

TEST(VehicleList, OneVehicleIsTheDefaultAndIsIndexedEverywhere) {
  SimulationSetup setup = testing::freeSwingSetup(0.2);
  setup.sim.duration_s = 0.05;
  Simulation sim(setup, std::make_unique<ConstantController>(plantModelFor(setup), ConstantGains{}),
                 std::make_shared<HoldStill>());
  EXPECT_EQ(sim.vehicleCount(), 1u);
  const SimSample s = sim.sample();
  ASSERT_EQ(s.vehicles.size(), 1u);
  ASSERT_EQ(s.body.vehicles.size(), 1u);
  ASSERT_EQ(s.aero.vehicles.size(), 1u);
  EXPECT_EQ(s.body.vehicles[0].p_W, Eigen::Vector3d(0, 0, 10));
  EXPECT_DOUBLE_EQ(s.vehicles[0].alpha_rad, 0.2);
  EXPECT_EQ(sim.state().vehicles.size(), 1u);
  EXPECT_THROW(sim.trueObservation(1), std::out_of_range);
}

TEST(VehicleList, TheEngineRefusesATeamUntilItCanBuildOne) {
  SimulationSetup setup;
  setup.vehicles.resize(2);
  try {
    Simulation sim(setup,
                   std::make_unique<ConstantController>(plantModelFor(setup), ConstantGains{}),
                   std::make_shared<HoldStill>());
    FAIL() << "two vehicles were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one vehicle"), std::string::npos) << e.what();
  }
  setup.vehicles.clear();
  EXPECT_THROW(
      Simulation(setup, std::make_unique<ConstantController>(PlantModel{}, ConstantGains{}),
                 std::make_shared<HoldStill>()),
      std::invalid_argument);
}

TEST(VehicleList, OneControllerPerVehicle) {
  SimulationSetup setup;
  std::vector<std::unique_ptr<Controller>> none;
  EXPECT_THROW(Simulation(setup, std::move(none), std::make_shared<HoldStill>()),
               std::invalid_argument);
}

TEST(BodyTable, AForceOnABodyTheModelDoesNotHaveIsRefused) {
  SimulationSetup setup;
  VehicleModel model(setup.vehicles[0].params, setup.payload, 9.81, 0.001);
  EXPECT_THROW(
      model.applyPointForces({PointForce{vehicleBody(1), Eigen::Vector3d::Zero(), {1, 0, 0}}}),
      std::out_of_range);
  EXPECT_THROW(
      model.applyPointForces({PointForce{linkBody(1), Eigen::Vector3d::Zero(), {1, 0, 0}}}),
      std::out_of_range);
  EXPECT_NO_THROW(
      model.applyPointForces({PointForce{linkBody(0), Eigen::Vector3d::Zero(), {1, 0, 0}}}));
  EXPECT_NE(vehicleBody(0), linkBody(0));  // same index, different kinds: different bodies
}

TEST(BodyTable, AStateFromAnotherVehicleCountIsRefused) {
  SimulationSetup setup;
  setup.sim.duration_s = 0.01;
  Simulation sim(setup, std::make_unique<ConstantController>(plantModelFor(setup), ConstantGains{}),
                 std::make_shared<HoldStill>());
  SimState state = sim.state();
  state.vehicles.push_back(state.vehicles.front());
  EXPECT_THROW(sim.setState(state), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
