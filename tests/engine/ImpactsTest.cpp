// The crash rule (engine/Impacts.hpp): any body meeting the ground or another body faster than
// its limit ends the run with Crashed, the message naming the bodies, the speed and the limit.
// Closed form: a body falling freely from rest through h meets its obstacle at sqrt(2 g h). The
// reported speed is the closing speed in the state before the step that first sees the contact,
// at most one step after the contact instant: within g dt of it (free fall: |a| = g), plus the
// ground's contact margin of 1e-4 m, worth g 1e-4 / v < 1e-3 m/s at these speeds.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "engine/Impacts.hpp"
#include "engine/Simulation.hpp"
#include "engine/SimulationTestSupport.hpp"

namespace slungsim {
namespace {

constexpr double kG = 9.81;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The speed tolerance derived above: one step of gravity and the contact margin.
double speedTolerance(const SimulationSetup& s) {
  return kG * s.sim.rates.physicsPeriod_s() + 1e-3;
}

ConstantGains rotorsOff() {
  ConstantGains g;
  g.hover_thrust_fraction = 0.0;
  return g;
}

/// A rod (0.2 m, point load with its 1 cm contact sphere) hanging straight down, everything at
/// rest, the load's sphere `h_m` above a ground at 0: vehicle and load fall together, the load
/// first.
SimulationSetup hangingRodDrop(double h_m) {
  SimulationSetup s;
  s.sim.ground.enabled = true;
  s.vehicles[0].initial.pitch_rad = 0.0;
  s.vehicles[0].initial.alpha_rad = 0.0;
  s.vehicles[0].initial.p_W_m = {
      0, 0, s.payload.rod_length_m + payloadCollisionRadius_m(s.payload) + h_m};
  s.payload.alpha_limit_enabled = false;
  s.sim.duration_s = 1.0;
  return s;
}

/// The slack-cable-liftoff body (0.6 kg vehicle, 0.1 kg load of radius 5 cm on a 1.5 m cable):
/// the load resting on the ground straight under the vehicle, whose centre is `distance_m`
/// above the load's.
SimulationSetup vehicleOverRestingLoad(double distance_m) {
  SimulationSetup s;
  s.sim.ground.enabled = true;
  s.payload.kind = PayloadKind::Cable;
  s.payload.cable.length_m = 1.5;
  s.payload.bob_radius_m = 0.05;
  s.vehicles[0].initial.pitch_rad = 0.0;
  s.vehicles[0].initial.alpha_rad = 0.0;
  s.vehicles[0].initial.p_W_m = {0, 0, s.payload.bob_radius_m + distance_m};
  s.vehicles[0].initial.load_distance_m = distance_m;
  s.sim.duration_s = 1.0;
  return s;
}

TEST(Impacts, ALoadDroppedFromHHitsTheGroundAtSqrt2ghAndAboveItsLimitCrashes) {
  // GIVEN the rotors off and the load's sphere 0.5 m above the ground: sqrt(2 g h) = 3.13 m/s,
  //       above the load's default limit of 2 m/s
  const SimulationSetup s = hangingRodDrop(0.5);
  const RunResult r = testing::runOpenLoop(s, rotorsOff()).result;
  const double v = std::sqrt(2 * kG * 0.5);
  // THEN the run ends at the load's touchdown with Crashed, the message naming the load, its
  // speed and its limit; the vehicle never touched
  ASSERT_EQ(r.status, RunStatus::Crashed) << r.message;
  EXPECT_NEAR(r.max_load_touchdown_speed_m_s, v, speedTolerance(s));
  EXPECT_EQ(r.load_touchdown_count, 1);
  EXPECT_EQ(r.touchdown_count, 0);
  EXPECT_NEAR(r.t_end_s, std::sqrt(2 * 0.5 / kG), 2 * s.sim.rates.physicsPeriod_s());
  EXPECT_TRUE(contains(r.message, "the load touched the ground at 3.1")) << r.message;
  EXPECT_TRUE(contains(r.message, "(limits.max_load_touchdown_speed_m_s = 2 m/s)")) << r.message;
}

TEST(Impacts, JustBelowItsLimitTheLoadLandsAndJustAboveItCrashes) {
  // GIVEN a 0.3 m drop of the load (2.43 m/s); the vehicle, which falls over the rod after the
  //       load stops, may land at any speed here
  SimulationSetup s = hangingRodDrop(0.3);
  s.sim.limits.max_touchdown_speed_m_s = kInf;
  const double v = std::sqrt(2 * kG * 0.3);
  const double margin = 2 * speedTolerance(s);  // twice the reported speed's error
  // WHEN the load's limit is just above that speed, THEN the run completes and reports it
  s.sim.limits.max_load_touchdown_speed_m_s = v + margin;
  const RunResult below = testing::runOpenLoop(s, rotorsOff()).result;
  EXPECT_EQ(below.status, RunStatus::Completed) << below.message;
  EXPECT_NEAR(below.max_load_touchdown_speed_m_s, v, speedTolerance(s));
  // WHEN it is just below, THEN the same fall crashes
  s.sim.limits.max_load_touchdown_speed_m_s = v - margin;
  const RunResult above = testing::runOpenLoop(s, rotorsOff()).result;
  EXPECT_EQ(above.status, RunStatus::Crashed) << above.message;
  EXPECT_TRUE(contains(above.message, "the load touched the ground")) << above.message;
}

TEST(Impacts, AChainsLoadIsTheBodyNamedWhenItLandsFirst) {
  // GIVEN a chain of 3 links (0.2 m each) hanging straight, its load's sphere 0.5 m up
  SimulationSetup s = hangingRodDrop(0.5);
  s.payload.kind = PayloadKind::Chain;
  ChainLink link;  // 0.2 m, 10 g of line; the load (mass_kg) at the last one's end
  link.line_mass_kg = 0.01;
  s.payload.chain.assign(3, link);
  s.vehicles[0].initial.p_W_m.z() = 0.6 + payloadCollisionRadius_m(s.payload) + 0.5;
  const RunResult r = testing::runOpenLoop(s, rotorsOff()).result;
  // THEN the contact is the last link's (the load's), at sqrt(2 g h)
  ASSERT_EQ(r.status, RunStatus::Crashed) << r.message;
  EXPECT_TRUE(contains(r.message, "the load touched the ground at 3.1")) << r.message;
  EXPECT_NEAR(r.max_load_touchdown_speed_m_s, std::sqrt(2 * kG * 0.5), speedTolerance(s));
}

TEST(Impacts, AVehicleFallingOntoTheLoadBelowItCrashesAtTheirClosingSpeed) {
  // GIVEN the rotors off, the vehicle's centre 0.95 m above the resting load's: the spheres
  //       (0.05 m each) meet after a fall of 0.85 m, at sqrt(2 g 0.85) = 4.08 m/s
  const SimulationSetup s = vehicleOverRestingLoad(0.95);
  const RunResult r = testing::runOpenLoop(s, rotorsOff()).result;
  const double v = std::sqrt(2 * kG * 0.85);
  // THEN Crashed, named as the two bodies meeting, against the smaller limit (the vehicle's)
  ASSERT_EQ(r.status, RunStatus::Crashed) << r.message;
  EXPECT_NEAR(r.max_vehicle_load_speed_m_s, v, speedTolerance(s));
  EXPECT_TRUE(contains(r.message, "the vehicle and the load touched at 4.0")) << r.message;
  EXPECT_TRUE(contains(r.message, "(limits.max_touchdown_speed_m_s = 2 m/s)")) << r.message;
  // and the load, resting from the start, landed at no speed at all
  EXPECT_EQ(r.load_touchdown_count, 1);
  EXPECT_EQ(r.max_load_touchdown_speed_m_s, 0.0);
}

TEST(Impacts, TheVehicleAndTheLoadAreHeldToTheSmallerOfTheirLimits) {
  SimulationSetup s = vehicleOverRestingLoad(0.95);
  const double v = std::sqrt(2 * kG * 0.85);
  const double margin = 2 * speedTolerance(s);
  // GIVEN both limits above the closing speed, THEN no crash: the line's minimum distance
  //       catches the vehicle, its sphere 1.5 mm clear of the ground
  s.sim.limits.max_touchdown_speed_m_s = v + margin;
  s.sim.limits.max_load_touchdown_speed_m_s = v + 2 * margin;
  const RunResult both = testing::runOpenLoop(s, rotorsOff()).result;
  EXPECT_EQ(both.status, RunStatus::Completed) << both.message;
  EXPECT_EQ(both.vehicle_load_contact_count, 1);
  EXPECT_NEAR(both.max_vehicle_load_speed_m_s, v, speedTolerance(s));
  // GIVEN the load's limit just below it, THEN it crashes, naming the load's limit
  s.sim.limits.max_load_touchdown_speed_m_s = v - margin;
  const RunResult load = testing::runOpenLoop(s, rotorsOff()).result;
  EXPECT_EQ(load.status, RunStatus::Crashed);
  EXPECT_TRUE(contains(load.message, "(limits.max_load_touchdown_speed_m_s = ")) << load.message;
}

TEST(Impacts, TouchingFromTheStartIsNotAnImpact) {
  // GIVEN the vehicle's sphere inside the load's at the start (cable, load 6 cm below it) and
  //       a limit of 0: any closing speed above 0 at an onset would crash
  SimulationSetup s = vehicleOverRestingLoad(0.06);
  s.sim.limits.max_touchdown_speed_m_s = 0.0;
  s.sim.limits.max_load_touchdown_speed_m_s = 0.0;
  s.sim.duration_s = 0.3;
  const RunResult r = testing::runOpenLoop(s, rotorsOff()).result;
  // THEN the fall that follows (4.5 cm, onto the line's minimum distance) is no new contact
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_EQ(r.vehicle_load_contact_count, 0);
}

TEST(Impacts, TheMessageNamesAChainLinkAsTheTelemetryDoes) {
  const Impact link{
      Impact::Pair::LinkGround, 1, 3.0, 2.0, "limits.max_load_touchdown_speed_m_s", 0.5};
  EXPECT_EQ(crashMessage(link, PayloadKind::Chain, 3),
            "crashed at t = 0.5 s: chain link 2 touched the ground at 3 m/s "
            "(limits.max_load_touchdown_speed_m_s = 2 m/s)");
  Impact load = link;
  load.link = 2;
  EXPECT_EQ(crashMessage(load, PayloadKind::Chain, 3),
            "crashed at t = 0.5 s: the load touched the ground at 3 m/s "
            "(limits.max_load_touchdown_speed_m_s = 2 m/s)");
}

}  // namespace
}  // namespace slungsim
