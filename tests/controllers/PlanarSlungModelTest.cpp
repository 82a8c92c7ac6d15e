// Tests of the independent planar reference model (tests/support/PlanarSlungModel.hpp) against
// closed-form properties of MODEL.md's Lagrangian.

#include "support/PlanarSlungModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/Attitude.hpp"

namespace slungsim::test {
namespace {

// Period from the upward zero crossings of alpha (linear interpolation), averaged.
double measuredPeriod_s(const PlanarParams& p, PlanarState s, const PlanarInputs& in, double dt_s,
                        double duration_s) {
  std::vector<double> crossings;
  double t = 0.0;
  while (t < duration_s) {
    const PlanarState next = rk4Step(p, s, in, dt_s);
    if (s.alpha_rad < 0.0 && next.alpha_rad >= 0.0) {
      crossings.push_back(t + dt_s * (-s.alpha_rad) / (next.alpha_rad - s.alpha_rad));
    }
    s = next;
    t += dt_s;
  }
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(PlanarSlungModelTest, EnergyIsConservedWithoutThrustOrTorque) {
  // GIVEN a free-falling vehicle (u = 0, tau = 0) with an odd gravity and a large swing,
  //       spinning, with bob inertia
  PlanarParams p;
  p.gravity_m_s2 = 3.7;
  p.bob_inertia_kgm2 = 2e-4;
  PlanarState s;
  s.alpha_rad = 1.2;
  s.x_dot_m_s = 0.7;
  s.z_dot_m_s = 2.0;
  s.theta_dot_rad_s = 0.5;
  s.alpha_dot_rad_s = -1.5;
  const double e0 = planarEnergy_J(p, s);
  // WHEN integrated for 10 s with RK4 at 1 kHz
  double max_drift = 0.0;
  for (int i = 0; i < 10000; ++i) {
    s = rk4Step(p, s, PlanarInputs{}, 1e-3);
    max_drift = std::max(max_drift, std::abs(planarEnergy_J(p, s) - e0));
  }
  // THEN T + V drifts by less than 1e-6 relative (a sign error in any coupling term breaks this)
  EXPECT_LT(max_drift / std::abs(e0), 1e-6);
  EXPECT_GT(std::abs(s.alpha_rad - 1.2), 1e-3);  // it really swung
}

TEST(PlanarSlungModelTest, FreeSwingFrequencyIncludesBaseRecoil) {
  // GIVEN hover thrust u = (M+m) g, tau = 0, a small swing alpha0 = 0.01 rad
  PlanarParams p;
  PlanarInputs in;
  in.thrust_N = (p.vehicle_mass_kg + p.payload_mass_kg) * p.gravity_m_s2;
  PlanarState s;
  s.alpha_rad = 0.01;
  // WHEN integrated for 10 s (about 13 periods)
  const double period = measuredPeriod_s(p, s, in, 1e-3, 10.0);
  // THEN omega^2 = (g/l)(M+m)/M within 0.1 % of the period (g/l alone would be 7 % off)
  const double omega = std::sqrt(p.gravity_m_s2 / p.rod_length_m *
                                 (p.vehicle_mass_kg + p.payload_mass_kg) / p.vehicle_mass_kg);
  EXPECT_NEAR(period, 2.0 * M_PI / omega, 1e-3 * 2.0 * M_PI / omega);
}

TEST(PlanarSlungModelTest, BobInertiaAddsToTheAlphaRow) {
  // GIVEN a bob inertia I_b (extension); small-angle theory:
  //       omega^2 = m g l / (m l^2 M/(M+m) + I_b)
  PlanarParams p;
  p.bob_inertia_kgm2 = 1e-3;
  PlanarInputs in;
  in.thrust_N = (p.vehicle_mass_kg + p.payload_mass_kg) * p.gravity_m_s2;
  PlanarState s;
  s.alpha_rad = 0.01;
  // WHEN the free swing is integrated
  const double period = measuredPeriod_s(p, s, in, 1e-3, 12.0);
  // THEN the period matches within 0.1 %
  const double M = p.vehicle_mass_kg, m = p.payload_mass_kg, l = p.rod_length_m;
  const double omega =
      std::sqrt(m * p.gravity_m_s2 * l / (m * l * l * M / (M + m) + p.bob_inertia_kgm2));
  EXPECT_NEAR(period, 2.0 * M_PI / omega, 1e-3 * 2.0 * M_PI / omega);
}

TEST(PlanarSlungModelTest, HorizontalMomentumIsConservedWhenThrustIsVertical) {
  // GIVEN theta = 0 (u sin(theta) = 0), hover thrust, a large swing and some drift
  PlanarParams p;
  PlanarInputs in;
  in.thrust_N = (p.vehicle_mass_kg + p.payload_mass_kg) * p.gravity_m_s2;
  PlanarState s;
  s.alpha_rad = 0.6;
  s.x_dot_m_s = 0.3;
  const double p0 = planarMomentumX_kg_m_s(p, s);
  // WHEN integrated for 10 s
  double max_dev = 0.0, max_vx_change = 0.0;
  for (int i = 0; i < 10000; ++i) {
    s = rk4Step(p, s, in, 1e-3);
    max_dev = std::max(max_dev, std::abs(planarMomentumX_kg_m_s(p, s) - p0));
    max_vx_change = std::max(max_vx_change, std::abs(s.x_dot_m_s - 0.3));
  }
  // THEN (M+m) xdot + m l cos(alpha) alphadot stays within 1e-9 kg m/s, while the vehicle
  //      velocity itself oscillates (the base recoils: > 0.01 m/s)
  EXPECT_LT(max_dev, 1e-9);
  EXPECT_GT(max_vx_change, 0.01);
}

TEST(PlanarSlungModelTest, SignConventionsMatchModelMd) {
  // GIVEN hover thrust
  PlanarParams p;
  PlanarInputs in;
  in.thrust_N = (p.vehicle_mass_kg + p.payload_mass_kg) * p.gravity_m_s2;
  // WHEN the vehicle is pitched positive, THEN it accelerates toward +x
  PlanarState tilted;
  tilted.theta_rad = 0.1;
  EXPECT_GT(planarDerivative(p, tilted.vector(), in)(4), 0.0);
  // WHEN the mass is displaced toward +x (alpha > 0), THEN alpha accelerates back (negative)
  //      and the vehicle is pulled toward +x
  PlanarState swung;
  swung.alpha_rad = 0.1;
  const auto d = planarDerivative(p, swung.vector(), in);
  EXPECT_LT(d(7), 0.0);
  EXPECT_GT(d(4), 0.0);
  // WHEN a positive torque is applied, THEN theta accelerates positive at tau / J
  in.torque_Nm = 0.075;
  EXPECT_NEAR(planarDerivative(p, PlanarState{}.vector(), in)(6), 10.0, 1e-12);
  // AND the observation's quaternion reads back as pitch theta
  EXPECT_NEAR(eulerZYX(planarObservation(tilted, 0.0).q_WB).pitch_rad, 0.1, 1e-12);
}

class ConstantCommand final : public Controller {
 public:
  int calls = 0;
  Command update(const Observation&, const Reference&) override {
    ++calls;
    Command c;
    c.thrust_N = 0.7 * 9.81;
    c.torque_B_Nm.y() = 1e-3;
    return c;
  }
  void reset() override {}
  std::string_view name() const override { return "test-constant"; }
};

class NoReference final : public ReferenceTrajectory {
 public:
  Reference at(double) const override { return {}; }
};

TEST(PlanarSlungModelTest, RunnerHoldsCommandsAndLogsAtItsRates) {
  // GIVEN a controller counting its calls, control every 4 ticks, log at 100 Hz, 1 s
  ConstantCommand controller;
  NoReference reference;
  const PlanarRun run =
      simulatePlanar(controller, reference, PlanarParams{}, PlanarState{}, 1e-3, 4, 1.0, 0.01);
  // THEN 251 control calls (t = 0, 0.004, ..., 1.0), 101 samples, and theta follows
  //      theta = 1/2 (tau/J) t^2 exactly (RK4 is exact for a constant acceleration)
  EXPECT_EQ(controller.calls, 251);
  ASSERT_EQ(run.samples.size(), 101u);
  EXPECT_NEAR(run.samples.back().t_s, 1.0, 1e-12);
  EXPECT_NEAR(run.final_state.theta_rad, 0.5 * (1e-3 / 0.0075) * 1.0, 1e-9);
  EXPECT_FALSE(run.diverged);
}

TEST(PlanarSlungModelTest, RejectsInvalidParameters) {
  ConstantCommand controller;
  NoReference reference;
  PlanarParams bad;
  bad.rod_length_m = 0.0;
  EXPECT_THROW(simulatePlanar(controller, reference, bad, PlanarState{}, 1e-3, 4, 1.0, 0.01),
               std::invalid_argument);
  EXPECT_THROW(
      simulatePlanar(controller, reference, PlanarParams{}, PlanarState{}, 1e-3, 0, 1.0, 0.01),
      std::invalid_argument);
}

}  // namespace
}  // namespace slungsim::test
