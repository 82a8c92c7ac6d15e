// The team's loop (engine/TeamSimulation.hpp) closed by the registered team laws: the triangle
// carried to a setpoint, a one-vehicle team against today's cable world, and two vehicles flown
// into each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "controllers/ControllerRegistry.hpp"
#include "controllers/TeamControllerRegistry.hpp"
#include "engine/RodAngles.hpp"
#include "engine/RotorFaults.hpp"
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

/// Today's cable world: the paper's vehicle with a 0.1 kg point load on a 1 m inextensible cable,
/// flown by sliding-mode (with alpha feedback) to 1 m ahead and 0.5 m up.
SimulationSetup cableWorld(double duration_s) {
  SimulationSetup s;
  s.payload.kind = PayloadKind::Cable;
  s.payload.mass_kg = 0.1;
  s.payload.cable.length_m = 1.0;
  s.sim.duration_s = duration_s;
  return s;
}

// GIVEN a one-vehicle team holding a point mass by one line, and today's cable world
// THEN the two fly the same flight: the vehicle's and the load's paths agree to 1e-5 m over 5 s.
// Not bit for bit: the team's tree is rooted at the load (the cable's at the vehicle), so the same
// arithmetic happens in another order; and the cable's load turns with its line (its inertia
// 1e-6 m L^2 about every axis), the team's payload freely: 1e-6 of the swing's inertia m L^2, over
// a 3 m flight a few micrometres. Measured: 2.5e-6 m for both (with a 1e-6 kg direction link at
// the load, since removed, it was 1.1e-5 m).
TEST(TeamSimulationOneVehicle, EqualsTodaysCableWorld) {
  const SimulationSetup single = cableWorld(5.0);
  const PlantModel plant = plantModelFor(single);
  Simulation cable(single, ControllerRegistry::builtIn().make("sliding-mode", "", {}, plant),
                   std::make_shared<SetpointReference>(Eigen::Vector3d(1.0, 0, 0.5), 0.0));
  TeamSetup team;
  team.bodies.vehicles = {single.vehicles[0].params};
  team.bodies.payload.mass_kg = 0.1;
  team.bodies.payload.inertia_P_kgm2 = Eigen::Vector3d::Constant(1e-6 * 0.1 * 1.0);
  team.bodies.payload.shape = PayloadShape::Sphere;
  TeamLine line;
  line.line.length_m = 1.0;
  team.bodies.lines = {line};
  // the cable world's start (the paper's Table 1): vehicle at x = 3 pitched by 0.1 rad, the line
  // at alpha = 0.1 (engine/RodAngles.hpp initialLineDirection)
  const InitialState& start = single.vehicles[0].initial;
  const Eigen::Vector3d down = initialLineDirection(start).d_W;
  team.initial.payload_p_W = start.p_W_m + 1.0 * down;
  team.initial.line_dir_W = {down};
  team.initial.vehicle_q_WB = {
      Eigen::Quaterniond(Eigen::AngleAxisd(start.pitch_rad, Eigen::Vector3d::UnitY()))};
  team.sim = single.sim;
  TeamSimulation pair(team, teamLaw("decentralized:sliding-mode", team),
                      std::make_shared<SetpointReference>(Eigen::Vector3d(1.0, 0, -0.5), 0.0));
  double vehicle_m = 0.0, load_m = 0.0;
  while (cable.step() && pair.step()) {
    vehicle_m = std::max(vehicle_m, (cable.vehicle().kinematics().vehicles[0].p_W -
                                     pair.bodies().kinematics().vehicles[0].p_W)
                                        .norm());
    load_m = std::max(
        load_m,
        (cable.vehicle().kinematics().p_mass_W - pair.bodies().kinematics().payload.p_W).norm());
  }
  EXPECT_EQ(cable.tick(), pair.tick());
  EXPECT_LT(vehicle_m, 1e-5);
  EXPECT_LT(load_m, 1e-5);
  // and it flew somewhere: the comparison is not of two vehicles standing still
  EXPECT_GT(cable.vehicle().kinematics().vehicles[0].p_W.x(), 0.9);
}

/// The triangle's abrupt stop: the payload's reference speeds up along x to 1 m/s over 3 s (from
/// t = 1 s), stops at once at t = 4 s and holds; the run ends at 10 s. Returns the largest swing
/// of the payload against the formation (TeamMetrics' definition) after the stop, and over the
/// last 2 s.
struct StopSwing {
  double after_stop_rad = 0.0, last_2_s_rad = 0.0;
  RunStatus status = RunStatus::Completed;
  std::string message;
};
StopSwing triangleAbruptStop(double swing_feedback_m_s_rad, double speed_m_s = 1.0) {
  const TeamSetup setup = triangleTeam(10.0);
  GainValues gains{{"swing_feedback_m_s_rad", swing_feedback_m_s_rad}};
  TeamSimulation sim(
      setup,
      TeamControllerRegistry::builtIn().make("cooperative-geometric", "", gains,
                                             teamPlantModel(setup)),
      std::make_shared<SawtoothVelocityReference>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                                                  speed_m_s, 3.0, 6.0, 1, 1.0, 0.0));
  StopSwing out;
  sim.addObserver(1, [&](const TeamSample& s) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const TeamKinematics::Body& v : s.bodies.vehicles) centroid += v.p_W / 3.0;
    const Eigen::Vector3d hang = s.bodies.payload.p_W - centroid;
    const double swing = std::atan2(hang.head<2>().norm(), -hang.z());
    if (s.t_s > 4.0) out.after_stop_rad = std::max(out.after_stop_rad, swing);
    if (s.t_s > 8.0) out.last_2_s_rad = std::max(out.last_2_s_rad, swing);
  });
  const RunResult r = sim.run();
  out.status = r.status;
  out.message = r.message;
  return out;
}

// GIVEN the triangle's abrupt stop flown by the cooperative law, without and with swing feedback
// THEN both come to rest, and the feedback (k_s = 0.5) lowers the swing after the stop, but
// settles more slowly (its integral of the swing: the last 2 s swing 0.019 rad against 0.003). The
// swing without it is the pendulum's: a payload at 1 m/s on 0.5 m lines whose top stops at once
// swings to acos(1 - v^2 / (2 g L)) = 0.46 rad. Measured: 0.533 rad without, 0.469 with. (At 1.5
// m/s the same k_s drives the thrusts into their 16 N limit and the team turns over at 5.9 s: a
// gain for a gentle stop only.)
TEST(TeamSimulationAbruptStop, SwingFeedbackLowersTheSwingAfterTheStop) {
  const StopSwing without = triangleAbruptStop(0.0), with = triangleAbruptStop(0.5);
  ASSERT_EQ(without.status, RunStatus::Completed);
  ASSERT_EQ(with.status, RunStatus::Completed);
  EXPECT_LT(without.last_2_s_rad, 0.01);
  EXPECT_LT(with.last_2_s_rad, 0.03);
  EXPECT_LT(with.after_stop_rad, without.after_stop_rad - 0.03);
  EXPECT_NEAR(without.after_stop_rad, std::acos(1 - 1.0 / (2 * 9.81 * 0.5)), 0.1);
}

// GIVEN the same stop at 1.5 m/s with k_s = 0.5, which saturates the thrusts
// THEN the team turns over, and the run says so: crashed, naming the vehicle, not "completed"
TEST(TeamSimulationAbruptStop, ATeamThatTurnsOverEndsAsCrashed) {
  const StopSwing flipped = triangleAbruptStop(0.5, 1.5);
  EXPECT_EQ(flipped.status, RunStatus::Crashed);
  EXPECT_NE(flipped.message.find("turned over"), std::string::npos) << flipped.message;
}

/// Four of the paper's vehicles over the corners of a 0.6 x 0.6 x 0.2 m, 0.6 kg box on 1 m lines,
/// hovering it at 0.5 m; rotor 1 of vehicle 2 keeps `thrust_fraction` of its force from t = 3 s.
RunResult boxWithAFault(const std::string& law, double thrust_fraction, TeamKinematics* end) {
  TeamSetup s;
  s.bodies.payload.mass_kg = 0.6;
  s.bodies.payload.shape = PayloadShape::Box;
  s.bodies.payload.box_size_m = Eigen::Vector3d(0.6, 0.6, 0.2);
  const double m = 0.6, a = 0.6, c = 0.2;  // a uniform box's principal moments
  s.bodies.payload.inertia_P_kgm2 =
      Eigen::Vector3d(m * (a * a + c * c) / 12, m * (a * a + c * c) / 12, m * (2 * a * a) / 12);
  for (std::size_t i = 0; i < 4; ++i) {
    s.bodies.vehicles.push_back(VehicleParams{});
    TeamLine l;
    l.vehicle = i;
    const double corner = M_PI / 4 + M_PI / 2 * static_cast<double>(i);
    l.point_P_m = Eigen::Vector3d(0.3 * std::sqrt(2.0) * std::cos(corner),
                                  0.3 * std::sqrt(2.0) * std::sin(corner), 0.1);
    l.line.length_m = 1.0;
    s.bodies.lines.push_back(l);
  }
  s.bodies.vehicles[2].faults = {RotorFault{1, 3.0, thrust_fraction}};
  s.sim.duration_s = 10.0;
  TeamSimulation sim(s, teamLaw(law, s),
                     std::make_shared<SetpointReference>(Eigen::Vector3d(0, 0, 0.5), 0.0));
  const RunResult r = sim.run();
  *end = sim.bodies().kinematics();
  return r;
}

// GIVEN four vehicles hovering a box, one rotor of vehicle 2 failing at t = 3 s
// THEN at half thrust the team holds the box (measured: 0.118 m off with the cooperative law, which
// has no integral action, 0.047 m with pid-cascade on every vehicle); with the rotor dead vehicle 2
// turns over within a second and the run is crashed, naming the vehicle and the fault in effect
TEST(TeamSimulationFaults, FourVehiclesLosingOneRotorOfOne) {
  for (const char* law : {"cooperative-geometric", "decentralized:pid-cascade"}) {
    TeamKinematics end;
    const RunResult half = boxWithAFault(law, 0.5, &end);
    EXPECT_EQ(half.status, RunStatus::Completed) << law << ": " << half.message;
    EXPECT_LT((end.payload.p_W - Eigen::Vector3d(0, 0, 0.5)).norm(), 0.2) << law;
    const RunResult dead = boxWithAFault(law, 0.0, &end);
    EXPECT_EQ(dead.status, RunStatus::Crashed) << law;
    EXPECT_NE(dead.message.find("vehicle 2 turned over"), std::string::npos) << dead.message;
    EXPECT_NE(dead.message.find("(vehicle 2: rotor 1 at thrust fraction 0 since t = 3 s)"),
              std::string::npos)
        << dead.message;
    EXPECT_LT(dead.t_end_s, 4.0);
  }
}

/// Every sample's payload and vehicle positions, attitudes and line tensions, in order.
struct Trace {
  std::vector<double> values;
  void record(const TeamSample& x) {
    for (int i = 0; i < 3; ++i) values.push_back(x.bodies.payload.p_W[i]);
    for (const TeamKinematics::Body& v : x.bodies.vehicles) {
      for (int i = 0; i < 3; ++i) values.push_back(v.p_W[i]);
      for (int i = 0; i < 9; ++i) values.push_back(v.R_WB.data()[i]);
    }
    values.insert(values.end(), x.line_tension_N.begin(), x.line_tension_N.end());
  }
};

// GIVEN the triangle's abrupt stop with swing feedback (the law's integral is state) and a rotor
// fault after the snapshot, for a team law with integrals in each vehicle's law too
// WHEN the state is taken at 3 s, the run continued, and the state restored into a new simulation
// THEN the continuation is the same bit for bit: every sample, the result and the metrics
TEST(TeamSimulationState, ARestoredTeamContinuesBitForBit) {
  for (const char* law : {"cooperative-geometric", "decentralized:pid-cascade"}) {
    TeamSetup setup = triangleTeam(7.0);
    setup.bodies.vehicles[1].faults = {RotorFault{3, 4.5, 0.8}};
    for (VehicleParams& v : setup.bodies.vehicles) v.rotors.motor_time_constant_s = 0.02;  // state
    const GainValues gains = std::string(law) == "cooperative-geometric"
                                 ? GainValues{{"swing_feedback_m_s_rad", 0.5}}
                                 : GainValues{};
    auto make = [&] {
      return std::make_unique<TeamSimulation>(
          setup, TeamControllerRegistry::builtIn().make(law, "", gains, teamPlantModel(setup)),
          std::make_shared<SawtoothVelocityReference>(
              Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 3.0, 6.0, 1, 1.0, 0.0));
    };
    const auto first = make();
    while (first->time_s() < 3.0) first->step();
    const TeamState snapshot = first->state();
    Trace a, b;
    first->addObserver(1, [&](const TeamSample& x) { a.record(x); });
    const RunResult ra = first->run();
    const auto second = make();
    second->setState(snapshot);
    second->addObserver(1, [&](const TeamSample& x) { b.record(x); });
    const RunResult rb = second->run();
    // (with swing feedback the stop and the fault together turn vehicle 1 over at 6.3 s: the
    // continuation must end the same way, at the same tick, with the same message)
    EXPECT_EQ(rb.status, ra.status) << law;
    EXPECT_EQ(rb.message, ra.message) << law;
    EXPECT_EQ(rb.ticks, ra.ticks) << law;
    ASSERT_EQ(a.values.size(), b.values.size()) << law;
    EXPECT_TRUE(a.values == b.values) << law;  // exact: every double equal
    EXPECT_EQ(second->metrics().payload_swing_max_rad, first->metrics().payload_swing_max_rad);
    EXPECT_EQ(second->metrics().lines[1].max_tension_N, first->metrics().lines[1].max_tension_N);
    EXPECT_EQ(second->metrics().payload_position_error_rms_m,
              first->metrics().payload_position_error_rms_m);
  }
}

}  // namespace
}  // namespace slungsim
