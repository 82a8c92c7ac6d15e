// The team's loop (engine/TeamSimulation.hpp) closed by the registered team laws: the triangle
// carried to a setpoint, a one-vehicle team against today's cable world, and two vehicles flown
// into each other.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <span>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/TeamControllerRegistry.hpp"
#include "engine/Simulation.hpp"
#include "engine/TeamSimulation.hpp"
#include "worlds/References.hpp"

namespace slungsim {
namespace {

/// RotorTM's triangle (issue 19) on 0.5 m lines under three of the paper's vehicles, at rest in
/// the hover formation with the payload's CoM at the origin.
TeamSetup triangleTeam(double duration_s) {
  TeamSetup s;
  s.bodies.payload.mass_kg = 0.25;
  s.bodies.payload.inertia_P_kgm2 = Eigen::Vector3d(6.01e-4, 5.89e-4, 1.076e-2);
  const Eigen::Vector3d points[3] = {
      {-0.154, -0.267, 0.011}, {0.308, 0.0, 0.011}, {-0.154, 0.267, 0.011}};
  for (std::size_t i = 0; i < 3; ++i) {
    s.bodies.vehicles.push_back(VehicleParams{});
    TeamLine l;
    l.vehicle = i;
    l.point_P_m = points[i];
    l.line.length_m = 0.5;
    s.bodies.lines.push_back(l);
  }
  s.sim.duration_s = duration_s;
  return s;
}

std::unique_ptr<TeamController> teamLaw(const std::string& name, const TeamSetup& setup) {
  return TeamControllerRegistry::builtIn().make(name, "", {}, teamPlantModel(setup));
}

class TeamLaws : public ::testing::TestWithParam<const char*> {};

// GIVEN the triangle at rest and a setpoint 1 m ahead and 0.5 m up
// THEN each law carries it there: within 5 cm after 12 s, level within 2 degrees, no crash
TEST_P(TeamLaws, CarryTheTriangleToASetpoint) {
  const TeamSetup setup = triangleTeam(12.0);
  TeamSimulation sim(setup, teamLaw(GetParam(), setup),
                     std::make_shared<SetpointReference>(Eigen::Vector3d(1.0, 0, 0.5), 0.0));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const TeamKinematics& k = sim.bodies().kinematics();
  EXPECT_LT((k.payload.p_W - Eigen::Vector3d(1.0, 0, 0.5)).norm(), 0.05);
  EXPECT_LT(std::acos(k.payload.R_WB(2, 2)), 2 * M_PI / 180);
  EXPECT_EQ(r.controller_failsafe_count, 0);
  for (const TeamMetrics::Line& line : sim.metrics().lines) EXPECT_GT(line.max_tension_N, 0.0);
  EXPECT_GT(sim.metrics().min_vehicle_gap_m, 0.2);
}
INSTANTIATE_TEST_SUITE_P(Registered, TeamLaws,
                         ::testing::Values("cooperative-geometric", "decentralized:pid-cascade",
                                           "decentralized:sliding-mode"));

/// Flies two vehicles with their own pid-cascade laws to swap sides across `point_W` (vehicle 0,
/// starting at -x, to +0.3 m of it; vehicle 1 to -0.3 m): into each other.
class SwapSides final : public TeamController {
 public:
  SwapSides(const TeamPlantModel& plant, const Eigen::Vector3d& point_W) : point_(point_W) {
    for (const PlantModel& p : plant.vehicles) {
      laws_.push_back(ControllerRegistry::builtIn().make("pid-cascade", "", {}, p));
    }
  }
  void update(std::span<const Observation> vehicles, const TeamPayloadState&, const Reference&,
              std::span<Command> commands) override {
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      Reference r;
      r.p_W = point_ + Eigen::Vector3d(i == 0 ? 0.3 : -0.3, 0, 0);
      commands[i] = laws_[i]->update(vehicles[i], r);
    }
  }
  void reset() override {
    for (auto& law : laws_) law->reset();
  }
  std::string_view name() const override { return "swap-sides"; }

 private:
  Eigen::Vector3d point_;
  std::vector<std::unique_ptr<Controller>> laws_;
};

// GIVEN two vehicles on a 1 m bar, flown to swap sides above its middle
// THEN the run ends as crashed when they meet, naming the vehicles
TEST(TeamSimulationCrash, TwoVehiclesFlownIntoEachOtherEndAsCrashed) {
  TeamSetup setup;
  for (std::size_t i = 0; i < 2; ++i) {
    setup.bodies.vehicles.push_back(VehicleParams{});
    TeamLine l;
    l.vehicle = i;
    l.point_P_m = Eigen::Vector3d(i == 0 ? -0.5 : 0.5, 0, 0);
    l.line.length_m = 1.0;
    setup.bodies.lines.push_back(l);
  }
  setup.bodies.payload.mass_kg = 0.2;
  setup.bodies.payload.inertia_P_kgm2 = Eigen::Vector3d(1e-4, 0.2 / 12, 0.2 / 12);
  setup.bodies.payload.shape = PayloadShape::Box;
  setup.sim.duration_s = 10.0;
  TeamSimulation sim(setup,
                     std::make_unique<SwapSides>(teamPlantModel(setup), Eigen::Vector3d(0, 0, 1.0)),
                     std::make_shared<SetpointReference>(Eigen::Vector3d::Zero(), 0.0));
  EXPECT_EQ(sim.metrics().min_vehicle_gap_m, std::numeric_limits<double>::infinity());
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Crashed) << r.message;
  EXPECT_NE(r.message.find("vehicles 0 and 1 touched"), std::string::npos) << r.message;
  EXPECT_GT(r.t_end_s, 0.1);
  EXPECT_LT(r.t_end_s, 10.0);
  EXPECT_LE(sim.metrics().min_vehicle_gap_m, 0.0);
}

}  // namespace
}  // namespace slungsim
