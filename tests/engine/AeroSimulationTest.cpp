// Aerodynamic force fields through the full Simulation (issue 3): terminal velocity of a body
// falling with drag, and the swing angle of the slung mass in a steady crosswind.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "controllers/ConstantController.hpp"
#include "controllers/SlidingModeController.hpp"
#include "engine/Simulation.hpp"
#include "support/SetpointTrajectory.hpp"

namespace slungsim {
namespace {

constexpr double kRho_kg_m3 = 1.225;
constexpr double kG_m_s2 = 9.81;

TEST(AeroSimulation, BodyReleasedWithDragReachesTerminalVelocity) {
  // GIVEN a vehicle with isotropic body drag C_d*A = 0.05 m^2, rotors off, released at rest
  //       1 km up in still air; the payload has no drag
  SimulationSetup setup;
  setup.vehicles[0].initial.p_W_m = {0, 0, 1000};
  setup.vehicles[0].initial.pitch_rad = 0.0;
  setup.vehicles[0].initial.alpha_rad = 0.0;
  setup.sim.duration_s = 12.0;
  setup.sim.gravity_m_s2 = kG_m_s2;
  const double cd_area_m2 = 0.05;
  AeroParams aero;
  aero.drag.air_density_kg_m3 = kRho_kg_m3;
  aero.drag.vehicle_cd_area_B_m2 = Eigen::Vector3d::Constant(cd_area_m2);
  ConstantGains gains;
  gains.hover_thrust_fraction = 0.0;
  setup.aero = aero;  // the Simulation builds the fields from the setup
  Simulation sim(setup, std::make_unique<ConstantController>(plantModelFor(setup), gains),
                 std::make_shared<test::SetpointTrajectory>(0.0, 1000.0));
  // WHEN it falls for 12 s (8 time constants v_t / g)
  SimSample last;
  sim.addObserver(10, [&](const SimSample& s) { last = s; });
  const RunResult result = sim.run();
  // THEN its speed is the terminal velocity sqrt(2 (M + m) g / (rho C_d A)) within 1%
  ASSERT_EQ(result.status, RunStatus::Completed) << result.message;
  const double total_mass_kg = setup.vehicles[0].params.mass_kg + setup.payload.mass_kg;
  const double v_terminal_m_s =
      std::sqrt(2.0 * total_mass_kg * kG_m_s2 / (kRho_kg_m3 * cd_area_m2));
  EXPECT_NEAR(-last.body.vehicles.front().v_W.z(), v_terminal_m_s, 0.01 * v_terminal_m_s);
  EXPECT_NEAR(last.body.v_mass_W.z(), last.body.vehicles.front().v_W.z(), 0.01 * v_terminal_m_s);
  EXPECT_LT(last.body.vehicles.front().p_W.z(), 1000.0 - 100.0);  // it really fell
}

TEST(AeroSimulation, MassSettlesAtDragOverGravitySwingAngleInSteadyCrosswind) {
  // GIVEN the sliding-mode controller holding (0, 0, 10) without beta feedback, the rod's
  //       lateral hinge free (with viscous bearing friction so the swing settles), and an
  //       8 m/s wind from +y acting on the slung mass only (150 mm sphere, C_d 0.47)
  SimulationSetup setup;
  setup.vehicles[0].initial.p_W_m = {0, 0, 10};
  setup.vehicles[0].initial.pitch_rad = 0.0;
  setup.vehicles[0].initial.alpha_rad = 0.0;
  setup.payload.beta_enabled = true;
  setup.payload.bearing_friction_Nm_s = 0.01;
  setup.sim.duration_s = 25.0;
  setup.sim.gravity_m_s2 = kG_m_s2;
  const double wind_m_s = 8.0, cd = 0.47, diameter_m = 0.15;
  AeroParams aero;
  aero.wind.mean.speed_m_s = wind_m_s;
  aero.wind.mean.from_azimuth_deg = 90.0;
  aero.drag.air_density_kg_m3 = kRho_kg_m3;
  aero.drag.mass_cd = cd;
  aero.drag.mass_diameter_m = diameter_m;
  SlidingModeGains gains;
  gains.k_alpha_m_s_rad = 0.0;
  gains.k_beta_m_s_rad = 0.0;
  setup.aero = aero;
  Simulation sim(setup, std::make_unique<SlidingModeController>(plantModelFor(setup), gains),
                 std::make_shared<test::SetpointTrajectory>(0.0, 10.0));
  // WHEN it has flown for 25 s; the last 3 s are averaged
  double tan_sum = 0.0, speed_max_m_s = 0.0;
  int n = 0;
  sim.addObserver(10, [&](const SimSample& s) {
    if (s.t_s < 22.0) return;
    const Eigen::Vector3d r = s.body.p_mass_W - s.body.vehicles.front().p_attachment_W;
    tan_sum += r.y() / -r.z();
    speed_max_m_s = std::max(speed_max_m_s, s.body.v_mass_W.norm());
    ++n;
  });
  const RunResult result = sim.run();
  ASSERT_EQ(result.status, RunStatus::Completed) << result.message;
  ASSERT_GT(n, 0);
  // THEN the mass is (nearly) at rest and hangs downwind (-y) at tan(beta) = F_drag / (m g),
  //      F_drag = 1/2 rho C_d (pi D^2 / 4) V^2, within 2%
  EXPECT_LT(speed_max_m_s, 0.02);
  const double area_m2 = std::numbers::pi * diameter_m * diameter_m / 4.0;
  const double drag_N = 0.5 * kRho_kg_m3 * cd * area_m2 * wind_m_s * wind_m_s;
  const double expected_tan = -drag_N / (setup.payload.mass_kg * kG_m_s2);
  EXPECT_NEAR(tan_sum / n, expected_tan, 0.02 * std::abs(expected_tan));
}

}  // namespace
}  // namespace slungsim
