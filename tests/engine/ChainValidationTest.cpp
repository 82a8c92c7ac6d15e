// Validation of the chain payload (spherical joints in btMultiBody) against closed-form physics
// and independent models (tests/support/ChainValidationSupport.hpp, no engine physics):
//   - the double pendulum's two normal-mode frequencies (closed form);
//   - the hanging chain's first mode: the discrete N-link eigenproblem and the continuum
//     (j_{0,1}/2) sqrt(g/L), with the convergence table N = 2..32;
//   - energy and momentum of a tumbling chain without gravity or thrust, against dt;
//   - a one-link chain is the (beta-enabled) rod, in a closed-loop abrupt-stop run.
// Every tolerance is stated against the integrator's error (semi-implicit Euler, O(dt)) or the
// amplitude of the small-oscillation experiment; none is a value copied from the engine.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SimulationTestSupport.hpp"
#include "controllers/ControllerRegistry.hpp"
#include "support/ChainValidationSupport.hpp"
#include "worlds/ScenarioLoader.hpp"

namespace slungsim {
namespace {

constexpr double kG = 9.81;

PayloadParams chainPayload(std::vector<ChainLink> links, double load_kg) {
  PayloadParams p;
  p.kind = PayloadKind::Chain;
  p.chain = std::move(links);
  p.mass_kg = load_kg;
  return p;
}

/// Under a held vehicle, from the planar configuration theta0 at rest: the modal coordinate
/// q(t) = shape' M theta(t) sampled every step for `duration_s`, and its period.
double heldModalPeriod_s(const PayloadParams& payload, const Eigen::VectorXd& theta0,
                         const Eigen::VectorXd& projector, double duration_s, double dt_s,
                         int* crossings = nullptr) {
  VehicleModel model(test::heldVehicle(), payload, kG, dt_s);
  InitialState initial;
  initial.p_W_m = {0, 0, 10};
  initial.pitch_rad = 0.0;
  initial.alpha_rad = 0.0;
  model.setInitialState(initial);
  const std::vector<double> theta(theta0.data(), theta0.data() + theta0.size());
  test::setPlanarChain(model, theta, std::vector<double>(theta.size(), 0.0));
  // The configuration written is the one the model reports.
  EXPECT_LT((test::planarAngles(model.kinematics()) - theta0).cwiseAbs().maxCoeff(), 1e-12);
  const double carried = test::kHeldVehicleMass_kg + payloadMass_kg(payload);
  std::vector<double> q;
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  q.reserve(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    q.push_back(projector.dot(test::planarAngles(model.kinematics())));
    test::holdVehicle(model, carried, kG);
    model.step();
  }
  return test::zeroCrossingPeriod_s(q, dt_s, crossings);
}

TEST(ChainValidation, DoublePendulumNormalModesMatchTheClosedFormWithinTheIntegratorsError) {
  // GIVEN two point masses on massless links under a held vehicle: m1 at the end of link 1 (its
  // end mass), m2 the load at the end of link 2 (whose own end mass is 0)
  const double l1 = 0.3, l2 = 0.2, m1 = 0.15, m2 = 0.1;
  const PayloadParams payload = chainPayload({{l1, m1, 0.0}, {l2, 0.0, 0.0}}, m2);
  // The closed form: with absolute angles t1, t2, T = 1/2 [(m1+m2) l1^2 t1'^2 + 2 m2 l1 l2 t1' t2'
  // + m2 l2^2 t2'^2], V = 1/2 g [(m1+m2) l1 t1^2 + m2 l2 t2^2]; det(K - w^2 M) = 0 is
  //   m1 l1 l2 w^4 - g (m1+m2)(l1+l2) w^2 + g^2 (m1+m2) = 0,
  //   w^2 = g [(m1+m2)(l1+l2) -+ sqrt((m1+m2)^2 (l1+l2)^2 - 4 m1 (m1+m2) l1 l2)] / (2 m1 l1 l2),
  // with the mode shape t2/t1 = (m1+m2)(g - w^2 l1) / (w^2 m2 l2) (first row of K - w^2 M).
  const double S = m1 + m2, root = std::sqrt(S * S * (l1 + l2) * (l1 + l2) - 4 * m1 * S * l1 * l2);
  // (The support's general N-link eigenproblem, used for the hanging chain below, agrees.)
  const test::ChainModes general = test::chainModes(payload.chain, m2, kG);
  for (int mode = 0; mode < 2; ++mode) {
    const double w2 = kG * (S * (l1 + l2) + (mode == 0 ? -root : root)) / (2 * m1 * l1 * l2);
    const double ratio = S * (kG - w2 * l1) / (w2 * m2 * l2);
    EXPECT_NEAR(general.omega_rad_s[mode], std::sqrt(w2), 1e-12 * std::sqrt(w2));
    // WHEN it starts at rest in that mode, 2 mrad at the larger angle (the amplitude shifts the
    // frequency by ~-a^2/16: 4e-5 at 10 mrad, measured), and swings for ten periods at 1 kHz
    Eigen::VectorXd theta0(2);
    theta0 << 1.0, ratio;
    theta0 *= 2e-3 / theta0.cwiseAbs().maxCoeff();
    const double period_s = 2 * M_PI / std::sqrt(w2);
    int crossings = 0;
    const double measured =
        heldModalPeriod_s(payload, theta0, theta0, 10 * period_s + 0.01, 1e-3, &crossings);
    EXPECT_GE(crossings, 9);
    // THEN the measured frequency is the closed form's within twice the errors the experiment
    // has: semi-implicit Euler raises a frequency by (w dt)^2/24 (its map's eigenvalues are
    // exp(+-i 2 asin(w dt / 2))): 9.9e-7 and 4.7e-6 here; the 2 mrad amplitude lowers it by at
    // most a^2/16 = 2.5e-7; the zero crossings are interpolated where the signal is straight.
    // Measured +9.5e-7 and +2.9e-6 (a link length wrong by 1e-4 moves them by ~5e-5).
    const double omega = 2 * M_PI / measured, expected = std::sqrt(w2);
    const double euler = std::pow(expected * 1e-3, 2) / 24, amplitude = std::pow(2e-3, 2) / 16;
    std::printf(
        "double pendulum mode %d: omega %.6f rad/s, closed form %.6f, rel. error %.2e (bound "
        "%.2e)\n",
        mode + 1, omega, expected, omega / expected - 1, 2 * (euler + amplitude));
    EXPECT_NEAR(omega / expected, 1.0, 2 * (euler + amplitude)) << "mode " << mode + 1;
  }
}

TEST(ChainValidation, HangingChainFirstModeConvergesToTheContinuumBesselFrequency) {
  // GIVEN a uniform chain of total mass 0.1 kg and length L = 1 m in N rigid links (line mass
  // only, a 1e-6 kg load), under a held vehicle
  const double L = 1.0, mass = 0.1, load = 1e-6;
  // The continuum: a hanging chain's small oscillations y(s) ~ J0(2 w sqrt(s/g)) with s measured
  // up from the free end; J0 vanishing at the top gives w1 = (j01 / 2) sqrt(g / L).
  const double j01 = 2.404825558, continuum = 0.5 * j01 * std::sqrt(kG / L);
  std::printf(
      "| N | simulated w1 [rad/s] | discrete eigen w1 | continuum w1 | sim vs eigen | "
      "eigen vs continuum | sim vs continuum |\n|---|---|---|---|---|---|---|\n");
  double previous_error = 1.0;
  for (int n : {2, 4, 8, 16, 32}) {
    std::vector<ChainLink> links(n, ChainLink{L / n, 0.0, mass / n});
    const PayloadParams payload = chainPayload(links, load);
    // The exact discrete chain: the linearised N-link pendulum of uniform rods (the support's
    // Lagrangian), independent of the engine.
    const test::ChainModes modes = test::chainModes(links, load, kG);
    const double eigen = modes.omega_rad_s[0];
    // WHEN it starts at rest in its first mode (0.01 rad at the largest link angle) and swings
    // for four periods at 1 kHz; the modal coordinate v1' M theta filters out any other mode
    Eigen::VectorXd shape = modes.shapes.col(0);
    shape *= 0.01 / shape.cwiseAbs().maxCoeff();
    const double period_s = 2 * M_PI / eigen;
    const double measured =
        2 * M_PI / heldModalPeriod_s(payload, shape, modes.mass * shape, 4 * period_s + 0.01, 1e-3);
    const double sim_vs_eigen = measured / eigen - 1, eigen_vs_cont = eigen / continuum - 1;
    const double sim_vs_cont = measured / continuum - 1;
    std::printf("| %d | %.5f | %.5f | %.5f | %+.2e | %+.2e | %+.2e |\n", n, measured, eigen,
                continuum, sim_vs_eigen, eigen_vs_cont, sim_vs_cont);
    // THEN the simulation is the discrete chain within twice the experiment's errors: Euler's
    // (w dt)^2/24 = 5.9e-7 (up) and the amplitude's at most a^2/16 = 6.3e-6 (down; 0.01 rad is
    // the largest link's angle, the others swing less). Measured -1.8e-6 to -3.3e-6.
    const double bound = 2 * (std::pow(eigen * 1e-3, 2) / 24 + std::pow(0.01, 2) / 16);
    EXPECT_NEAR(sim_vs_eigen, 0.0, bound) << "N = " << n;
    // ... and the error against the continuum at least halves with every doubling of N (it is
    // second order in 1/N: measured 3.5x to 4.8x per doubling)
    EXPECT_LT(std::abs(sim_vs_cont), 0.5 * previous_error) << "N = " << n;
    previous_error = std::abs(sim_vs_cont);
  }
  // ... to below 0.1 % at N = 32 (measured 2.3e-5)
  EXPECT_LT(previous_error, 1e-3);
}

// --- Conservation: a tumbling 5-link chain, no gravity, no thrust --------------------------------

const std::vector<ChainLink> kTumblingChain = {{0.20, 0.05, 0.02},
                                               {0.15, 0.04, 0.02},
                                               {0.25, 0.05, 0.01},
                                               {0.10, 0.03, 0.03},
                                               {0.20, 0.0, 0.02}};
constexpr double kTumblingLoad_kg = 0.1;

struct EnergyMomentum {
  double energy_J = 0.0;
  Eigen::Vector3d momentum_W = Eigen::Vector3d::Zero();
};

/// Kinetic energy and linear momentum summed over the bodies from the reported kinematics: the
/// vehicle, each link's uniform line (its midpoint, its own r l^2/12 about the perpendicular
/// axes), each end point mass (the load at the last), and the engine's documented tiny axial
/// inertia 1e-6 m l^2 of links made of point masses (VehicleModel.hpp).
EnergyMomentum sumOverBodies(const VehicleParams& v, const BodyKinematics& k) {
  EnergyMomentum s;
  s.energy_J =
      0.5 * v.mass_kg * k.vehicles.front().v_W.squaredNorm() +
      0.5 * k.vehicles.front().w_B.dot(v.inertia_B_kgm2.cwiseProduct(k.vehicles.front().w_B));
  s.momentum_W = v.mass_kg * k.vehicles.front().v_W;
  for (std::size_t i = 0; i < kTumblingChain.size(); ++i) {
    const ChainLink& c = kTumblingChain[i];
    const LinkKinematics& l = k.links[i];
    const double end = c.end_mass_kg + (i + 1 == kTumblingChain.size() ? kTumblingLoad_kg : 0.0);
    const double axial = l.w_W.dot(l.dir_W);
    const double perp2 = l.w_W.squaredNorm() - axial * axial;
    const double axial_inertia = 1e-6 * (end + c.line_mass_kg) * c.length_m * c.length_m;
    s.energy_J += 0.5 * end * l.v_end_W.squaredNorm() +
                  0.5 * c.line_mass_kg * l.v_mid_W.squaredNorm() +
                  0.5 * c.line_mass_kg * c.length_m * c.length_m / 12.0 * perp2 +
                  0.5 * axial_inertia * axial * axial;
    s.momentum_W += end * l.v_end_W + c.line_mass_kg * l.v_mid_W;
  }
  return s;
}

struct Drift {
  double energy_rel = 0.0, momentum_rel = 0.0;
};

Drift tumble(double dt_s, double duration_s) {
  PayloadParams payload = chainPayload(kTumblingChain, kTumblingLoad_kg);
  payload.hinge_offset_m = 0.05;  // off the CoM: the chain turns the vehicle
  const VehicleParams vehicle;    // the paper's 0.6 kg vehicle, free
  VehicleModel model(vehicle, payload, 0.0, dt_s);
  InitialState initial;
  initial.p_W_m = {0, 0, 0};
  initial.v_W_m_s = {1.0, 0.5, -0.3};
  initial.w_B_rad_s = {0.3, -0.5, 0.2};
  initial.alpha_rad = 0.4;
  initial.beta_rad = -0.2;
  model.setInitialState(initial);
  // Bent joints turning every which way (fixed "random" numbers).
  MultibodyState s = model.state();
  const double bend[5][3] = {
      {0.1, 0.3, 0.0}, {-0.4, 0.2, 0.1}, {0.3, -0.5, 0.2}, {0.2, 0.6, -0.1}, {-0.3, -0.2, 0.3}};
  const double rate[5][3] = {
      {1.5, -2.0, 0.3}, {-2.5, 1.0, -0.5}, {3.0, 2.0, 0.8}, {-1.0, -3.0, 0.2}, {2.0, 1.5, -1.0}};
  for (int i = 1; i < 5; ++i) {
    const Eigen::Vector3d axis(bend[i][0], bend[i][1], bend[i][2]);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(axis.norm(), axis.normalized()));
    s.joint_positions[4 * i + 0] = q.x();
    s.joint_positions[4 * i + 1] = q.y();
    s.joint_positions[4 * i + 2] = q.z();
    s.joint_positions[4 * i + 3] = q.w();
  }
  for (int i = 0; i < 5; ++i) {
    for (int c = 0; c < 3; ++c) s.joint_velocities[3 * i + c] = rate[i][c];
  }
  model.setState(s);
  const EnergyMomentum start = sumOverBodies(vehicle, model.kinematics());
  // The engine's own energy and momentum are these sums (an independent check of them).
  EXPECT_NEAR(model.mechanicalEnergy_J(), start.energy_J, 1e-12 * start.energy_J);
  EXPECT_LT((model.linearMomentum_W() - start.momentum_W).norm(), 1e-12 * start.momentum_W.norm());
  Drift d;
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < steps; ++i) {
    model.step();
    const EnergyMomentum now = sumOverBodies(vehicle, model.kinematics());
    d.energy_rel = std::max(d.energy_rel, std::abs(now.energy_J / start.energy_J - 1));
    d.momentum_rel = std::max(d.momentum_rel,
                              (now.momentum_W - start.momentum_W).norm() / start.momentum_W.norm());
  }
  return d;
}

TEST(ChainValidation, TumblingChainConservesEnergyAndMomentumToFirstOrderInDt) {
  // GIVEN a free 0.6 kg vehicle with a 5-link chain (line and end masses, 0.1 kg load) bent and
  // turning in 3-D, attachment 5 cm below the CoM, no gravity, no thrust
  // WHEN it tumbles for 1.5 s at dt = 1, 0.5, 0.25 ms
  const double dts[3] = {1e-3, 5e-4, 2.5e-4};
  Drift d[3];
  for (int i = 0; i < 3; ++i) d[i] = tumble(dts[i], 1.5);
  for (int i = 0; i < 3; ++i) {
    std::printf("dt %.2e s: max |E/E0 - 1| %.3e, max |P - P0|/|P0| %.3e\n", dts[i], d[i].energy_rel,
                d[i].momentum_rel);
  }
  const double energy_order = std::log2(d[0].energy_rel / d[2].energy_rel) / 2;
  const double momentum_order = std::log2(d[0].momentum_rel / d[2].momentum_rel) / 2;
  std::printf("observed order: energy %.2f, momentum %.2f\n", energy_order, momentum_order);
  // THEN both errors are small at 1 kHz (energy 1 %, momentum 0.5 %) ...
  EXPECT_LT(d[0].energy_rel, 1e-2);
  EXPECT_LT(d[0].momentum_rel, 5e-3);
  // ... and they are integration error: each halving of dt halves them (first order: Bullet's
  // semi-implicit Euler in the joint coordinates conserves neither exactly; a wrong mass,
  // inertia or force would leave an error that does not shrink)
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(d[i + 1].energy_rel, 0.6 * d[i].energy_rel);
    EXPECT_LT(d[i + 1].momentum_rel, 0.6 * d[i].momentum_rel);
  }
  EXPECT_NEAR(energy_order, 1.0, 0.25);
  EXPECT_NEAR(momentum_order, 1.0, 0.25);
}

// --- One link = the rod ------------------------------------------------------------------------

struct Track {
  std::vector<SimSample> samples;
  RunResult result;
};

Track abruptStop(bool chain, double physics_hz) {
  // The abrupt-stop world (its sliding-mode controller, Table 1), the ramp brought forward to
  // t = 1 s so the stop comes at 6 s of a 9 s run; 3-D: a lateral swing beta(0) = 0.1 rad.
  Scenario sc = ScenarioLoader::loadFile(
      ScenarioLoader::resolve("abrupt-stop"),
      {"duration_s=9", "reference.start_s=1",
       "rates.physics_hz=" + std::to_string(static_cast<int>(physics_hz)), "initial.beta_rad=0.1",
       "payload.beta_enabled=true", "payload.alpha_limit.enabled=false"});
  SimulationSetup setup = sc.setup;
  // The rod: alpha and beta hinges and no stop, free in 3-D as the spherical joint is.
  // Both fly with the controller built for the rod's plant.
  auto controller = ControllerRegistry::builtIn().make(sc.controller.name, sc.controller.preset,
                                                       sc.controller.gains, plantModelFor(setup));
  if (chain) {
    setup.payload.kind = PayloadKind::Chain;
    setup.payload.chain = {ChainLink{setup.payload.rod_length_m, 0.0, 0.0}};
    // The rod's beta gimbal is a 1e-6 kg point at the attachment, here the vehicle's CoM: the
    // same mass on the chain's vehicle (without it the two part by ~5e-5 m over the run).
    setup.vehicles[0].params.mass_kg += VehicleModel::kGimbalMass_kg;
  }
  Simulation sim(setup, std::move(controller), makeReference(sc.reference));
  Track t;
  sim.addObserver(static_cast<int>(physics_hz / 100.0),
                  [&](const SimSample& s) { t.samples.push_back(s); });
  t.result = sim.run();
  return t;
}

struct RodChainDeviation {
  double angle_rad = 0.0, position_m = 0.0, peak_alpha_rad = 0.0;
};

RodChainDeviation compareRodAndChain(double physics_hz) {
  const Track rod = abruptStop(false, physics_hz), chain = abruptStop(true, physics_hz);
  EXPECT_EQ(rod.result.status, RunStatus::Completed) << rod.result.message;
  EXPECT_EQ(chain.result.status, RunStatus::Completed) << chain.result.message;
  EXPECT_EQ(rod.samples.size(), chain.samples.size());
  RodChainDeviation d;
  for (std::size_t i = 0; i < std::min(rod.samples.size(), chain.samples.size()); ++i) {
    const SimSample &a = rod.samples[i], &b = chain.samples[i];
    d.angle_rad = std::max({d.angle_rad,
                            std::abs(a.vehicles.front().alpha_rad - b.vehicles.front().alpha_rad),
                            std::abs(a.vehicles.front().beta_rad - b.vehicles.front().beta_rad)});
    d.position_m =
        std::max({d.position_m, (a.body.vehicles.front().p_W - b.body.vehicles.front().p_W).norm(),
                  (a.body.p_mass_W - b.body.p_mass_W).norm()});
    d.peak_alpha_rad = std::max(d.peak_alpha_rad, std::abs(a.vehicles.front().alpha_rad));
  }
  std::printf(
      "%.0f Hz: max |rod - chain| alpha/beta %.2e rad, vehicle/load %.2e m (peak alpha "
      "%.2f rad)\n",
      physics_hz, d.angle_rad, d.position_m, d.peak_alpha_rad);
  return d;
}

TEST(ChainValidation, OneLinkChainIsTheRodInTheClosedLoopAbruptStop) {
  // GIVEN the abrupt stop flown once with the rod (alpha and beta hinges, no stop) and once with
  // a one-link chain of the same length whose end carries the same load
  // WHEN both fly it at 1 kHz and at 4 kHz
  const RodChainDeviation at_1khz = compareRodAndChain(1000.0);
  const RodChainDeviation at_4khz = compareRodAndChain(4000.0);
  // THEN the swing is large (the stop throws the load), and the two agree within 1e-4 rad and
  // 1e-4 m at 1 kHz (measured 1.4e-5 rad, 1.1e-5 m): they are the same mechanics in different
  // coordinates (two hinge angles vs a quaternion), so they differ by the integrator's O(dt) error
  EXPECT_GT(at_1khz.peak_alpha_rad, 0.3);
  EXPECT_LT(at_1khz.angle_rad, 1e-4);
  EXPECT_LT(at_1khz.position_m, 1e-4);
  // ... which shrinks with dt (measured: 4x for 4x smaller steps)
  EXPECT_LT(at_4khz.angle_rad, 0.4 * at_1khz.angle_rad);
  EXPECT_LT(at_4khz.position_m, 0.4 * at_1khz.position_m);
}

}  // namespace
}  // namespace slungsim
