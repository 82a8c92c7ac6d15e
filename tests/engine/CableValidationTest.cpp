// Validation of the cable payload (a direction link on a spherical joint, the load on a slider
// along it; inextensible: a unilateral limit distance <= L; elastic: a tension-only spring-
// damper) against closed-form physics and the rod:
//   - taut, it is the (beta-enabled) rod;
//   - slack, the load flies ballistically; the line only pulls (the tension recovered from the
//     load's own momentum balance is never negative), and hanging at rest it carries m g;
//   - re-tautening is a perfectly inelastic 1-D collision of vehicle and load: momentum kept,
//     no relative speed along the line after it, kinetic energy lost 1/2 mu v_rel^2;
//   - elastic: static stretch m g L / EA, axial frequency sqrt(k / mu).
// Tolerances are stated against the integrator's error (semi-implicit Euler, O(dt)).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SimulationTestSupport.hpp"
#include "support/ChainValidationSupport.hpp"

namespace slungsim {
namespace {

constexpr double kG = 9.81;

PayloadParams cablePayload(double length_m, double load_kg, double EA_N = 0.0,
                           double damping_ratio = 0.0) {
  PayloadParams p;
  p.kind = PayloadKind::Cable;
  p.mass_kg = load_kg;
  p.cable = CableParams{length_m, EA_N, damping_ratio};
  return p;
}

/// Sets the cable's joint rates so that the load moves at v_rel_W relative to the attachment
/// (the vehicle not turning): d_dot = v . dir along the line, omega = dir x v / d across it, in
/// the direction link's frame (SimState.hpp: spherical rates are relative, in the link frame).
void setLoadVelocity(VehicleModel& model, const Eigen::Vector3d& v_rel_W) {
  MultibodyState s = model.state();
  const Eigen::Vector4d& b = s.base_rotation_BW_xyzw;
  const Eigen::Matrix3d R_WB = Eigen::Quaterniond(b[3], b[0], b[1], b[2]).conjugate().matrix();
  const std::vector<double>& q = s.joint_positions;
  const Eigen::Matrix3d R_WL = R_WB * Eigen::Quaterniond(q[3], q[0], q[1], q[2]).matrix();
  const Eigen::Vector3d dir = -R_WL.col(2);
  const double d = q[4];
  const Eigen::Vector3d w_L = R_WL.transpose() * (dir.cross(v_rel_W) / d);
  s.joint_velocities = {w_L.x(), w_L.y(), w_L.z(), v_rel_W.dot(dir)};
  model.setState(s);
}

InitialState at(double alpha_rad, double load_distance_m = 0.0) {
  InitialState s;
  s.p_W_m = {0, 0, 10};
  s.pitch_rad = 0.0;
  s.alpha_rad = alpha_rad;
  s.load_distance_m = load_distance_m;
  return s;
}

// --- Taut: the rod ----------------------------------------------------------------------------

struct Swing {
  std::vector<SimSample> samples;
  RunResult result;
};

Swing hoverSwing(bool cable, double physics_hz) {
  SimulationSetup s = testing::freeSwingSetup(0.4);
  s.sim.duration_s = 3.0;
  s.sim.rates.physics_rate_hz = physics_hz;
  s.sim.rates.control_period_ticks = static_cast<int>(physics_hz / 250.0);
  s.vehicles[0].initial.alpha_rate_rad_s = 0.5;
  s.vehicles[0].initial.beta_rad = 0.25;
  s.vehicles[0].initial.beta_rate_rad_s = -0.8;
  s.payload.rod_length_m = 0.5;
  if (cable) {
    s.payload = cablePayload(0.5, s.payload.mass_kg);
  } else {
    s.payload.beta_enabled = true;  // free in 3-D, as the cable
    s.payload.alpha_limit_enabled = false;
  }
  Swing w;
  auto controller = std::make_unique<ConstantController>(plantModelFor(s), ConstantGains{});
  Simulation sim(s, std::move(controller), std::make_shared<testing::HoldStill>());
  sim.addObserver(static_cast<int>(physics_hz / 100.0),
                  [&](const SimSample& x) { w.samples.push_back(x); });
  w.result = sim.run();
  return w;
}

struct RodCableDeviation {
  double position_m = 0.0, min_tension_N = 1e9;
};

RodCableDeviation compareRodAndCable(double physics_hz) {
  const Swing rod = hoverSwing(false, physics_hz), cable = hoverSwing(true, physics_hz);
  EXPECT_EQ(rod.result.status, RunStatus::Completed);
  EXPECT_EQ(cable.result.status, RunStatus::Completed);
  EXPECT_EQ(rod.samples.size(), cable.samples.size());
  RodCableDeviation d;
  for (std::size_t i = 0; i < std::min(rod.samples.size(), cable.samples.size()); ++i) {
    const BodyKinematics &a = rod.samples[i].body, &b = cable.samples[i].body;
    d.position_m = std::max({d.position_m, (a.p_mass_W - b.p_mass_W).norm(),
                             (a.vehicles.front().p_W - b.vehicles.front().p_W).norm()});
    if (i > 0)
      d.min_tension_N = std::min(d.min_tension_N, cable.samples[i].vehicles.front().line_tension_N);
  }
  std::printf("%.0f Hz: max |rod - cable| position %.2e m, min tension %.3f N\n", physics_hz,
              d.position_m, d.min_tension_N);
  return d;
}

TEST(CableValidation, TautInextensibleCableIsTheRod) {
  // GIVEN a 0.5 m inextensible cable and a 0.5 m rod on alpha and beta hinges (no stop), the
  // same 3-D swing (alpha 0.4, beta 0.25 rad, both turning), the vehicle free, hover thrust
  // WHEN both swing for 3 s at 1 kHz and at 4 kHz
  const RodCableDeviation at_1khz = compareRodAndCable(1000.0);
  const RodCableDeviation at_4khz = compareRodAndCable(4000.0);
  // THEN the line stays taut (a pendulum's tension m (g cos + l w^2) > 0) ...
  EXPECT_GT(at_1khz.min_tension_N, 0.5);
  // ... and vehicle and load follow the rod's paths within 1 mm at 1 kHz: the same mechanics in
  // other coordinates, apart by the integrator's O(dt) error, which shrinks with dt
  EXPECT_LT(at_1khz.position_m, 1e-3);
  EXPECT_LT(at_4khz.position_m, 0.4 * at_1khz.position_m);
}

// --- Slack: ballistic flight, tension only pulls ---------------------------------------------

double ballisticError_m(double dt_s, double* flight_s) {
  // Held vehicle carrying only itself (the line is slack); the load 0.4 m out at alpha 0.3,
  // thrown up and sideways at (1, 0, 2) m/s
  const PayloadParams payload = cablePayload(1.0, 0.1);
  VehicleModel model(test::heldVehicle(), payload, kG, dt_s);
  model.setInitialState(at(0.3, 0.4));
  const Eigen::Vector3d v0(1.0, 0.0, 2.0);
  setLoadVelocity(model, v0);
  const Eigen::Vector3d p0 = model.kinematics().p_mass_W;
  EXPECT_LT((model.kinematics().v_mass_W - v0).norm(), 1e-12);
  double error = 0.0;
  int n = 0;
  while (model.kinematics().links[0].length_m < 1.0 - 1e-3 && n < 100000) {
    const double t = n * dt_s;
    const Eigen::Vector3d ballistic = p0 + v0 * t - 0.5 * kG * t * t * Eigen::Vector3d::UnitZ();
    error = std::max(error, (model.kinematics().p_mass_W - ballistic).norm());
    test::holdVehicle(model, test::kHeldVehicleMass_kg, kG);
    model.step();
    // A step that ends slack had no tension (the one that tightens the line has).
    if (model.kinematics().links[0].length_m < 1.0 - 1e-9) {
      EXPECT_EQ(model.lineTension_N(), 0.0);
    }
    ++n;
  }
  *flight_s = n * dt_s;
  return error;
}

TEST(CableValidation, SlackLoadFliesBallistically) {
  // WHEN the slack load flies until the line is within 1 mm of taut, at dt = 1 ms, 250 us, 62.5 us
  double flight[3] = {0, 0, 0}, error[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) error[i] = ballisticError_m(1e-3 / std::pow(4.0, i), &flight[i]);
  std::printf(
      "ballistic flight %.3f s: max |p - (p0 + v0 t - g t^2/2)| %.2e m (1 kHz), %.2e m "
      "(4 kHz), %.2e m (16 kHz)\n",
      flight[0], error[0], error[1], error[2]);
  // THEN it follows p0 + v0 t - 1/2 g t^2 z to the integrator's error: Bullet integrates the
  // line's polar coordinates (a direction turning at up to 5 rad/s 0.36 m from the attachment,
  // a length) with semi-implicit Euler, O(dt): within 1 cm at 1 kHz (measured 7.3 mm), and
  // falling 4x with every 4x smaller step (a model error, a force on a slack line, would not)
  EXPECT_GT(flight[0], 0.3);
  EXPECT_LT(error[0], 1e-2);
  EXPECT_LT(error[1], 0.3 * error[0]);
  EXPECT_LT(error[2], 0.3 * error[1]);
}

TEST(CableValidation, HangingAtRestTheLineCarriesTheWeight) {
  // GIVEN a 0.1 kg load hanging at rest on a taut 1 m line under a held vehicle
  const double m = 0.1;
  VehicleModel model(test::heldVehicle(), cablePayload(1.0, m), kG, 1e-3);
  model.setInitialState(at(0.0));
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    test::holdVehicle(model, test::kHeldVehicleMass_kg + m, kG);
    model.step();
    worst = std::max(worst, std::abs(model.lineTension_N() / (m * kG) - 1));
  }
  // THEN the tension is m g within 1e-6 relative over 1 s, and the line keeps its length
  std::printf("hanging: max |T / (m g) - 1| %.2e, length %.12f m\n", worst,
              model.kinematics().links[0].length_m);
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(model.kinematics().links[0].length_m, 1.0, 1e-9);
}

struct Bobbing {
  int slack_steps = 0, jerks = 0;
  double min_pull_N = 1e9, max_pull_N = 0, mismatch_N = 0, across_N = 0;
};

Bobbing bob(double dt) {
  // A held vehicle driven up and down, z = A sin(w t) with A w^2 = 1.8 g (it pulls down faster
  // than the load can fall: the line goes slack, then jerks taut, every cycle), and a load on a
  // 1 m line swinging at alpha 0.2, for 3 s.
  const double m = 0.1, A = 0.05, w = std::sqrt(1.8 * kG / A);
  const double M = test::kHeldVehicleMass_kg;
  VehicleModel model(test::heldVehicle(), cablePayload(1.0, m), kG, dt);
  InitialState s = at(0.2);
  s.v_W_m_s = {0, 0, A * w};
  model.setInitialState(s);
  Bobbing b;
  bool was_slack = false;
  const int steps = static_cast<int>(std::lround(3.0 / dt));
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    const BodyKinematics before = model.kinematics();
    const Eigen::Vector3d force(0, 0, M * (kG - A * w * w * std::sin(w * t)) + m * kG);
    model.applyPointForces({PointForce{vehicleBody(0), before.vehicles.front().p_W, force}});
    model.step();
    const BodyKinematics& after = model.kinematics();
    // The line's pull on the load from the load's own momentum balance over the step,
    // m (v1 - v0) / dt = m g + F, resolved along the line (pulling = toward the attachment).
    const Eigen::Vector3d F =
        m * (after.v_mass_W - before.v_mass_W) / dt + m * kG * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d dir = before.links[0].dir_W;
    const double pull = -F.dot(dir);
    b.min_pull_N = std::min(b.min_pull_N, pull);
    b.max_pull_N = std::max(b.max_pull_N, pull);
    b.across_N = std::max(b.across_N, (F + pull * dir).norm());
    b.mismatch_N = std::max(b.mismatch_N, std::abs(pull - model.lineTension_N()));
    const bool slack = after.links[0].length_m < 1.0 - 1e-9;
    b.slack_steps += slack;
    b.jerks += was_slack && !slack;
    was_slack = slack;
  }
  std::printf(
      "bobbing, dt %.2e s: %d slack steps, %d jerks, pull from momentum in [%.3g, %.3g] "
      "N, |momentum - reported| <= %.2e N, across the line <= %.2e N\n",
      dt, b.slack_steps, b.jerks, b.min_pull_N, b.max_pull_N, b.mismatch_N, b.across_N);
  return b;
}

TEST(CableValidation, TensionNeverPushesThroughRepeatedSlackAndJerks) {
  // WHEN a load on a line is shaken slack and taut for 3 s at dt = 1 ms and 250 us
  const Bobbing at_1khz = bob(1e-3), at_4khz = bob(2.5e-4);
  // THEN the line went slack and jerked taut repeatedly ...
  EXPECT_GT(at_1khz.jerks, 3);
  EXPECT_GT(at_1khz.slack_steps, 300);
  // ... and never pushed: the line's force on the load, recovered from the load's momentum, is
  // never below -1 mN (1e-3 m g; measured -0.47 mN, in slack flight: the O(dt) error of the
  // polar coordinates seen in the ballistic test, 4x smaller at 4 kHz) ...
  EXPECT_GT(at_1khz.min_pull_N, -1e-3 * 0.1 * kG);
  EXPECT_GT(at_4khz.min_pull_N, 0.3 * at_1khz.min_pull_N);
  // ... it is the reported tension within 1 mN, and it acts along the line within 0.5 % of the
  // peak jerk (the line turns during the jerk's step: an O(dt) term, 4x smaller at 4 kHz)
  EXPECT_LT(at_1khz.mismatch_N, 1e-3);
  EXPECT_LT(at_1khz.across_N, 5e-3 * at_1khz.max_pull_N);
  EXPECT_LT(at_4khz.across_N / at_4khz.max_pull_N, 0.3 * at_1khz.across_N / at_1khz.max_pull_N);
}

struct Jerk {
  double momentum_error = 0.0, momentum = 0.0, peak_tension_N = 0.0, length_m = 0.0;
  double rate_after_m_s = 0.0, speed_apart_m_s = 0.0, energy_lost_J = 0.0;
};

/// No gravity, no thrust: a free 0.6 kg vehicle moving at (0.3, -0.2, 0.1) m/s and a 0.1 kg load
/// `distance_m` out on a slack 1 m line (at alpha 0.5), flying away from it along the line at
/// v_rel (a 1-D collision: no turning, so the coordinates add no error), for 0.37 s.
Jerk jerk(double distance_m, double v_rel, double M, double m) {
  VehicleModel model(VehicleParams{}, cablePayload(1.0, m), 0.0, 1e-3);
  InitialState s = at(0.5, distance_m);
  s.v_W_m_s = {0.3, -0.2, 0.1};
  model.setInitialState(s);
  setLoadVelocity(model, v_rel * model.kinematics().links[0].dir_W);
  auto kinetic = [&](const BodyKinematics& k) {
    return 0.5 * M * k.vehicles.front().v_W.squaredNorm() + 0.5 * m * k.v_mass_W.squaredNorm();
  };
  auto momentum = [&](const BodyKinematics& k) {
    return Eigen::Vector3d(M * k.vehicles.front().v_W + m * k.v_mass_W);
  };
  const Eigen::Vector3d p0 = momentum(model.kinematics());
  const double e0 = kinetic(model.kinematics());
  Jerk j;
  j.momentum = p0.norm();
  for (int i = 0; i < 370; ++i) {
    model.step();
    j.momentum_error = std::max(j.momentum_error, (momentum(model.kinematics()) - p0).norm());
    j.peak_tension_N = std::max(j.peak_tension_N, model.lineTension_N());
  }
  const BodyKinematics& k = model.kinematics();
  j.length_m = k.links[0].length_m;
  j.rate_after_m_s = k.links[0].length_rate_m_s;
  j.speed_apart_m_s = (k.v_mass_W - k.vehicles.front().v_W).norm();
  j.energy_lost_J = e0 - kinetic(k);
  return j;
}

TEST(CableValidation, ReTauteningIsAPerfectlyInelasticCollisionOfVehicleAndLoad) {
  // GIVEN vehicle and load flying apart along a slack line at 1.5 m/s, the gap (0.4 m less 0 to
  // 0.75 mm) making the line tighten at different points within a 1 ms step
  const double M = 0.6 + VehicleModel::kGimbalMass_kg;  // the line's direction link sits at the
  const double m = 0.1, v_rel = 1.5;                    // attachment, the vehicle's CoM
  const double mu = M * m / (M + m), closed_form = 0.5 * mu * v_rel * v_rel;
  for (double distance_m : {0.6, 0.60025, 0.6005, 0.60075}) {
    // WHEN it flies until the line is taut (0.27 s) and 0.1 s beyond
    const Jerk j = jerk(distance_m, v_rel, M, m);
    std::printf(
        "jerk from %.5f m: |P - P0| <= %.2e kg m/s, after: d %.12f m, d_dot %.2e m/s, "
        "energy lost %.9f J vs 1/2 mu v^2 = %.9f J, peak tension %.1f N\n",
        distance_m, j.momentum_error, j.length_m, j.rate_after_m_s, j.energy_lost_J, closed_form,
        j.peak_tension_N);
    // THEN the line jerked taut (an impulsive tension) and kept its length ...
    EXPECT_GT(j.peak_tension_N, 10.0);
    EXPECT_NEAR(j.length_m, 1.0, 1e-9);
    // ... the total momentum is kept to round-off across the jerk ...
    EXPECT_LT(j.momentum_error, 1e-12 * j.momentum);
    // ... the bodies move together afterwards, whatever the phase (no rebound) ...
    EXPECT_LT(std::abs(j.rate_after_m_s), 1e-9);
    EXPECT_LT(j.speed_apart_m_s, 1e-9);
    // ... and the kinetic energy lost is the inelastic collision's 1/2 mu v_rel^2 (round-off)
    EXPECT_NEAR(j.energy_lost_J, closed_form, 1e-9);
  }
}

// --- Elastic line -------------------------------------------------------------------------------

TEST(CableValidation, ElasticLineStretchesByMgLOverEA) {
  // GIVEN a 0.1 kg load on a 1.5 m line of EA = 2000 N (damping ratio 0.5), held vehicle,
  // released at the unstretched length
  const double m = 0.1, L = 1.5, EA = 2000.0;
  VehicleModel model(test::heldVehicle(), cablePayload(L, m, EA, 0.5), kG, 1e-3);
  model.setInitialState(at(0.0));
  // WHEN it settles for 1 s (the axial mode, 115 rad/s, decays at 58 1/s)
  for (int i = 0; i < 1000; ++i) {
    test::holdVehicle(model, test::kHeldVehicleMass_kg + m, kG);
    model.step();
  }
  // THEN the stretch is m g L / EA and the tension m g to round-off: the static state is a fixed
  // point of the discrete step (k delta = m g exactly, whatever dt), and the transient has
  // decayed by exp(-58) (< 1e-25). What remains is the length's round-off: the stretch is the
  // difference of two lengths of 1.5 m, one ulp of which (2.2e-16 m) is 3.0e-13 of the stretch;
  // the tension is k times it. Measured -1.2e-12 and -1.0e-12 (4 ulp); bound 30 ulp, 1e-11.
  const double stretch = model.kinematics().links[0].length_m - L, expected = m * kG * L / EA;
  std::printf(
      "elastic: stretch %.6e m, m g L / EA %.6e m (rel. error %.2e), tension %.6f N (rel. "
      "error %.2e)\n",
      stretch, expected, stretch / expected - 1, model.lineTension_N(),
      model.lineTension_N() / (m * kG) - 1);
  EXPECT_NEAR(stretch / expected, 1.0, 1e-11);
  EXPECT_NEAR(model.lineTension_N() / (m * kG), 1.0, 1e-11);
}

TEST(CableValidation, ElasticAxialModeOscillatesAtSqrtKOverReducedMass) {
  // GIVEN the paper's free 0.6 kg vehicle in hover (a force (M + m) g at its CoM) and a 0.1 kg
  // load on an undamped 1.5 m, EA = 2000 N line, hanging straight, released at half the static
  // stretch (delta = m g / k) so that the line stays taut (tension between m g / 2 and 3 m g / 2)
  const double m = 0.1, L = 1.5, EA = 2000.0, dt = 1e-3;
  const VehicleParams vehicle;
  VehicleModel model(vehicle, cablePayload(L, m, EA, 0.0), kG, dt);
  model.setInitialState(at(0.0));
  const double k = EA / L, delta = m * kG / k;
  MultibodyState s = model.state();
  s.joint_positions[4] = L + 0.5 * delta;
  model.setState(s);
  // WHEN it oscillates for 0.6 s (about 12 periods)
  std::vector<double> offset;
  double min_tension = 1e9;
  for (int i = 0; i < 600; ++i) {
    offset.push_back(model.kinematics().links[0].length_m - (L + delta));
    model.applyPointForces({PointForce{vehicleBody(0), model.kinematics().vehicles.front().p_W,
                                       Eigen::Vector3d(0, 0, (vehicle.mass_kg + m) * kG)}});
    model.step();
    min_tension = std::min(min_tension, model.lineTension_N());
  }
  // THEN the relative coordinate oscillates at sqrt(k / mu), mu = M m / (M + m) the reduced
  // mass (not sqrt(k / m): the vehicle recoils), raised by semi-implicit Euler's frequency error
  // (w dt)^2 / 24 = 6.48e-4 (measured +6.50e-4; sqrt(k / m) would be -7.4 %): the error is that
  // term within 20 % of it
  int crossings = 0;
  const double omega = 2 * M_PI / test::zeroCrossingPeriod_s(offset, dt, &crossings);
  const double M = vehicle.mass_kg + VehicleModel::kGimbalMass_kg, mu = M * m / (M + m);
  const double expected = std::sqrt(k / mu);
  std::printf(
      "elastic axial mode: omega %.4f rad/s, sqrt(k/mu) %.4f, rel. error %.2e "
      "(sqrt(k/m) %.4f), min tension %.4f N\n",
      omega, expected, omega / expected - 1, std::sqrt(k / m), min_tension);
  EXPECT_GE(crossings, 10);
  EXPECT_GT(min_tension, 0.25 * m * kG);
  const double euler = std::pow(expected * dt, 2) / 24;
  EXPECT_NEAR(omega / expected - 1, euler, 0.2 * euler);
}

}  // namespace
}  // namespace slungsim
