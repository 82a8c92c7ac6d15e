// The rod's hinge stop, solved speculatively (engine/VehicleModelStop.cpp): each step ends at
// the stop at the latest and the next stops the relative motion, a perfectly inelastic impact.
// Without a ground the model steps the rod directly and solves the stop itself; with one the
// world's solver solves the same rows. Checked here against each other, against the closed form
// of an inelastic lock (momentum and angular momentum kept, the kinetic energy of the locked
// body what is left), and against Bullet's own joint limit (the model before it).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "MultibodyStateFlat.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim {
namespace {

constexpr double kStop = M_PI / 4;

using testing::flattenState;

PayloadParams rodWithStop(bool beta) {
  PayloadParams p;
  p.alpha_limit_enabled = true;
  p.alpha_limit_rad = kStop;
  p.beta_enabled = beta;
  p.rod_mass_kg = 0.02;
  p.bob_radius_m = 0.02;
  p.hinge_offset_m = 0.05;
  return p;
}

GroundParams farGround() {  // forces the world path; nothing ever touches it
  GroundParams g;
  g.enabled = true;
  g.height_m = -1e6;
  return g;
}

InitialState swingIntoTheStop(bool beta) {
  InitialState s;
  s.v_W_m_s = {1, -0.5, 0.2};
  s.w_B_rad_s = {0.3, -0.2, 0.1};
  s.pitch_rad = 0.1;
  s.alpha_rad = 0.5;
  s.alpha_rate_rad_s = 6.0;  // passes pi/4 within 0.1 s, and again after each rebound swing
  s.beta_rad = beta ? 0.3 : 0.0;
  s.beta_rate_rad_s = beta ? -5.0 : 0.0;
  return s;
}

struct Comparison {
  double largest_difference = 0.0;  ///< over every coordinate and rate, or the hinge angles
  double peak_hinge_rad = 0.0;      ///< of the first model
};

/// Steps both models for `seconds` under the same rotor forces: hover thrust, varied by
/// `variation` (1: +-30 % and +-20 % on two rotors, turning the vehicle).
Comparison compare(VehicleModel& a, VehicleModel& b, double seconds, double dt,
                   double variation = 1.0, bool hinges_only = false) {
  Comparison c;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt, f = 0.7 * 9.81 / 4;
    const RotorValues rotors = {f * (1 + variation * 0.3 * std::sin(7 * t)), f,
                                f * (1 - variation * 0.2 * std::cos(5 * t)), f};
    a.applyRotorForces(rotors);
    b.applyRotorForces(rotors);
    a.step();
    b.step();
    if (hinges_only) {
      const double d = std::abs(a.hinges().alpha_q_rad - b.hinges().alpha_q_rad);
      c.largest_difference = std::max(c.largest_difference, d);
    } else {
      const std::vector<double> x = flattenState(a.state()), y = flattenState(b.state());
      for (std::size_t j = 0; j < x.size(); ++j) {
        c.largest_difference = std::max(c.largest_difference, std::abs(x[j] - y[j]));
      }
    }
    c.peak_hinge_rad = std::max(c.peak_hinge_rad, std::abs(a.hinges().alpha_q_rad));
  }
  return c;
}

class HingeStop : public ::testing::TestWithParam<bool> {};

TEST_P(HingeStop, DirectSolveEqualsTheWorldSolverOnTheSameRows) {
  // GIVEN a rod that hits its stop again and again (alpha only, and alpha + beta: two coupled
  // stops), stepped directly (no ground) and through the world's solver (a ground far below)
  const bool beta = GetParam();
  const VehicleParams vehicle;
  const double dt = 1e-3;
  VehicleModel direct(vehicle, rodWithStop(beta), 9.81, dt);
  VehicleModel world(vehicle, rodWithStop(beta), 9.81, dt, farGround());
  direct.setInitialState(swingIntoTheStop(beta));
  world.setInitialState(swingIntoTheStop(beta));
  // WHEN both run 3 s
  const Comparison c = compare(direct, world, 3.0, dt);
  const double peak = c.peak_hinge_rad, worst = c.largest_difference;
  // THEN the stop was reached and held (the hinge never beyond it by more than round-off) ...
  EXPECT_GT(peak, kStop - 1e-9);
  EXPECT_LT(peak, kStop + 1e-12);
  // ... and the two agree to round-off: the same rows, solved by one division (or Gauss-Seidel
  // to 1e-15 for two stops) here and by Bullet's 10 Gauss-Seidel sweeps there, in a different
  // order of floating-point operations. 3 s of a chaotic swing amplify 1e-16 per step; measured
  // 0 (alpha: the same operations) and 8e-15 (alpha + beta). A wrong Jacobian, sign or bound
  // differs by > 1e-3.
  std::printf("direct vs world solver, largest coordinate difference over 3 s: %.3g\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST_P(HingeStop, AStopNeverReachedChangesNoBit) {
  // GIVEN a swing that stays 0.2 rad inside the stop, through the direct step with its stop
  // and through the world path with Bullet's joint limit (the model before the direct step)
  const bool beta = GetParam();
  const VehicleParams vehicle;
  const double dt = 1e-3;
  VehicleModel direct(vehicle, rodWithStop(beta), 9.81, dt);
  VehicleModel bullet(vehicle, rodWithStop(beta), 9.81, dt, {}, HingeStopModel::BulletJointLimit);
  InitialState s = swingIntoTheStop(beta);
  s.alpha_rad = 0.3;
  s.alpha_rate_rad_s = 1.0;
  s.beta_rate_rad_s = beta ? -0.5 : 0.0;
  s.w_B_rad_s = {0.0, 0.0, 0.0};
  direct.setInitialState(s);
  bullet.setInitialState(s);
  const Comparison c = compare(direct, bullet, 3.0, dt, 0.05);
  // THEN every coordinate agrees bit for bit, every step (difference exactly 0)
  EXPECT_EQ(c.largest_difference, 0.0);
  EXPECT_LT(c.peak_hinge_rad, kStop - 0.1);
}

INSTANTIATE_TEST_SUITE_P(AlphaOnlyAndAlphaBeta, HingeStop, ::testing::Values(false, true));

/// The planar (x-z) impact, gravity and rotors off: the rod swings into its stop and locks.
struct Impact {
  double kinetic_before_J = 0, kinetic_after_J = 0;
  double locked_rate_closed_rad_s = 0, kinetic_locked_closed_J = 0;
  double vehicle_rate_after_rad_s = 0, hinge_after_rad = 0, hinge_rate_after_rad_s = 0;
  Eigen::Vector3d momentum_before_W, momentum_after_W;
  double angular_y_before = 0, angular_y_after = 0;
};

/// Angular momentum about the world origin, y component: vehicle plus the rod link (its mass at
/// its centre of mass, its inertia about it), from the kinematics alone.
double angularMomentumY(const VehicleModel& m, const PayloadMassProperties& rod) {
  const BodyKinematics& k = m.kinematics();
  const VehicleKinematics& v = k.vehicles.front();
  const LinkKinematics& l = k.links.front();
  const Eigen::Vector3d I_B = m.vehicleParams().inertia_B_kgm2;
  const Eigen::Vector3d p_rod = l.p_top_W + rod.com_distance_m * l.dir_W;
  const Eigen::Vector3d v_rod = l.v_top_W + l.w_W.cross(rod.com_distance_m * l.dir_W);
  const Eigen::Vector3d L = m.vehicleParams().mass_kg * v.p_W.cross(v.v_W) +
                            v.R_WB * I_B.cwiseProduct(v.w_B) +
                            rod.link_mass_kg * p_rod.cross(v_rod) + rod.inertia_perp_kgm2 * l.w_W;
  return L.y();
}

Impact lockImpact(double dt, double direction) {
  VehicleParams vehicle;
  PayloadParams payload = rodWithStop(false);
  const double M = vehicle.mass_kg, m_bob = payload.mass_kg, m_rod = payload.rod_mass_kg;
  const double l = payload.rod_length_m, h = payload.hinge_offset_m, r = payload.bob_radius_m;
  // The rod link's mass properties, written out here from the parameters: a uniform rod (its
  // own centre at l/2, m l^2/12) and a solid sphere at l (2/5 m r^2), about their common centre.
  PayloadMassProperties rod;
  rod.link_mass_kg = m_bob + m_rod;
  rod.com_distance_m = (m_bob * l + m_rod * l / 2) / rod.link_mass_kg;
  const double lc = rod.com_distance_m;
  rod.inertia_perp_kgm2 = 0.4 * m_bob * r * r + m_bob * (l - lc) * (l - lc) + m_rod * l * l / 12 +
                          m_rod * (l / 2 - lc) * (l / 2 - lc);
  VehicleModel model(vehicle, payload, 0.0, dt);
  InitialState s;
  s.pitch_rad = 0.0;
  s.alpha_rad = direction * (kStop - 0.05);
  s.alpha_rate_rad_s = direction * 4.0;  // reaches the stop after about 12 ms
  s.v_W_m_s = {0.3, 0, -0.2};
  model.setInitialState(s);
  Impact out;
  out.kinetic_before_J = model.mechanicalEnergy_J();  // g = 0: all kinetic
  out.momentum_before_W = model.linearMomentum_W();
  out.angular_y_before = angularMomentumY(model, rod);
  // The locked body: vehicle CoM at the origin of its frame, hinge h below, the rod's centre at
  // lc along the rod at the stop. Its inertia about the common centre (parallel axes, x-z).
  const Eigen::Vector2d p_vehicle(0, 0);
  const Eigen::Vector2d p_rod(lc * std::sin(kStop), -h - lc * std::cos(kStop));
  const Eigen::Vector2d c = (M * p_vehicle + rod.link_mass_kg * p_rod) / (M + rod.link_mass_kg);
  const double I_locked = vehicle.inertia_B_kgm2.y() + rod.inertia_perp_kgm2 +
                          M * (p_vehicle - c).squaredNorm() +
                          rod.link_mass_kg * (p_rod - c).squaredNorm();
  // Until the step that ends on the stop, then the one that stops the relative motion: the
  // locked body, measured at once (later, without gravity, the spin may lift the rod off).
  int steps = 0;
  while (std::abs(model.hinges().alpha_q_rad) < kStop - 1e-12 && steps < 1000) {
    model.step();
    ++steps;
  }
  model.step();
  const BodyKinematics& k = model.kinematics();
  const Eigen::Vector3d P = out.momentum_before_W;
  const double M_total = M + rod.link_mass_kg;
  const Eigen::Vector3d c_W =
      (M * k.vehicles[0].p_W + rod.link_mass_kg * (k.links[0].p_top_W + lc * k.links[0].dir_W)) /
      M_total;
  // Angular momentum about the common centre, kept by the internal impulse: L_origin - c x P.
  const double L_c = out.angular_y_before - c_W.cross(P).y();
  out.locked_rate_closed_rad_s = L_c / I_locked;
  out.kinetic_locked_closed_J = P.squaredNorm() / (2 * M_total) + 0.5 * L_c * L_c / I_locked;
  out.kinetic_after_J = model.mechanicalEnergy_J();
  out.momentum_after_W = model.linearMomentum_W();
  out.angular_y_after = angularMomentumY(model, rod);
  out.vehicle_rate_after_rad_s = (k.vehicles[0].R_WB * k.vehicles[0].w_B).y();
  out.hinge_after_rad = model.hinges().alpha_q_rad;
  out.hinge_rate_after_rad_s = model.hinges().alpha_qd_rad_s;
  return out;
}

TEST(HingeStopImpact, LocksInelasticallyKeepingMomentumWithTheClosedFormEnergyLoss) {
  for (const double direction : {1.0, -1.0}) {
    SCOPED_TRACE(direction > 0 ? "upper stop" : "lower stop");
    // GIVEN the rod swinging into its stop at 4 rad/s, no gravity, no thrust
    const Impact fine = lockImpact(1e-4, direction), coarse = lockImpact(1e-3, direction);
    for (const Impact* run : {&fine, &coarse}) {
      // THEN the rod rests on the stop: exactly at it, no relative rate (round-off only) ...
      EXPECT_NEAR(std::abs(run->hinge_after_rad), kStop, 1e-12);
      EXPECT_NEAR(run->hinge_rate_after_rad_s, 0.0, 1e-9);
    }
    // ... and momentum is kept by the internal impulse, up to the O(dt) error with which
    // semi-implicit Euler in joint coordinates keeps Cartesian momentum at all (ConservationTest):
    // measured 1.2e-4 of |P| at 0.1 ms, 10x that at 1 ms.
    const double dp_fine = (fine.momentum_after_W - fine.momentum_before_W).norm();
    const double dp_coarse = (coarse.momentum_after_W - coarse.momentum_before_W).norm();
    EXPECT_LT(dp_fine, 1e-3 * fine.momentum_before_W.norm());
    EXPECT_LT(dp_fine, 0.3 * dp_coarse);
    // ... angular momentum and the locked body's rate and energy match the closed form of a
    // perfectly inelastic lock: the rate L_c / I_locked, the kinetic energy P^2 / 2M + L_c^2 /
    // 2 I_locked, the loss the rest. Semi-implicit Euler keeps angular momentum only to O(dt),
    // so each error must shrink ~10x from dt = 1 ms to 0.1 ms (a wrong impulse, e.g. one that
    // rebounds or stops the vehicle's rotation too, would not shrink) and be small at 0.1 ms.
    const double loss_closed = fine.kinetic_before_J - fine.kinetic_locked_closed_J;
    const double loss = fine.kinetic_before_J - fine.kinetic_after_J;
    std::printf(
        "impact: kinetic %.6f J -> %.6f J (closed form %.6f J, loss %.4f %% of it off); "
        "locked rate %.6f rad/s (closed form %.6f)\n",
        fine.kinetic_before_J, fine.kinetic_after_J, fine.kinetic_locked_closed_J,
        100 * std::abs(loss - loss_closed) / loss_closed, fine.vehicle_rate_after_rad_s,
        fine.locked_rate_closed_rad_s);
    EXPECT_GT(loss_closed, 0.1 * fine.kinetic_before_J);  // a real impact: 19 % of it lost
    auto err = [](const Impact& r) {
      return std::abs(r.kinetic_after_J - r.kinetic_locked_closed_J) / r.kinetic_locked_closed_J;
    };
    auto rate_err = [](const Impact& r) {
      return std::abs(r.vehicle_rate_after_rad_s - r.locked_rate_closed_rad_s) /
             std::abs(r.locked_rate_closed_rad_s);
    };
    EXPECT_LT(err(fine), 2e-3);
    EXPECT_LT(err(fine), 0.3 * err(coarse));
    EXPECT_LT(rate_err(fine), 2e-3);
    EXPECT_LT(rate_err(fine), 0.3 * rate_err(coarse));
    EXPECT_LT(std::abs(fine.angular_y_after - fine.angular_y_before),
              2e-3 * std::abs(fine.angular_y_before));
  }
}

/// The first impact on the stop of a free swing (hover thrust): what the hinge does around it.
struct FirstImpact {
  double approach_rate_rad_s = 0;  ///< hinge rate on the step before the stop is reached
  double overshoot_rad = 0;        ///< largest |q| - stop over the impact
  double rebound_rate_rad_s = 0;   ///< hinge rate away from the stop 5 steps after
  int identical_steps = 0;         ///< steps equal bit for bit to the speculative stop's
};

FirstImpact firstImpact(HingeStopModel stop_model, double dt) {
  const VehicleParams vehicle;
  VehicleModel model(vehicle, rodWithStop(false), 9.81, dt, {}, stop_model);
  VehicleModel reference(vehicle, rodWithStop(false), 9.81, dt);
  model.setInitialState(swingIntoTheStop(false));
  reference.setInitialState(swingIntoTheStop(false));
  const double f = 0.7 * 9.81 / 4;
  FirstImpact out;
  bool same = true;
  int after = -1;
  for (int i = 0; i < 2000 && after < 5; ++i) {
    const double rate_before = model.hinges().alpha_qd_rad_s;
    for (VehicleModel* m : {&model, &reference}) {
      m->applyRotorForces({f, f, f, f});
      m->step();
    }
    same = same && flattenState(model.state()) == flattenState(reference.state());
    if (same) out.identical_steps = i + 1;
    const double q = model.hinges().alpha_q_rad;
    if (after < 0 && std::abs(q) >= kStop - 1e-12) {
      after = 0;
      out.approach_rate_rad_s = std::abs(rate_before);
    }
    if (after >= 0) {
      out.overshoot_rad = std::max(out.overshoot_rad, std::abs(q) - kStop);
      if (++after == 5)
        out.rebound_rate_rad_s = -std::copysign(1.0, q) * model.hinges().alpha_qd_rad_s;
    }
  }
  return out;
}

TEST(HingeStopImpact, DiffersFromBulletsJointLimitByItsOvershootAndRebound) {
  // GIVEN the free swing into the stop at ~6 rad/s with the speculative stop (direct) and with
  // Bullet's joint limit (world path: it lets the rod pass the stop by up to the approach rate
  // times dt, then pushes the overshoot back out at 0.2 of it per step), at 1 and 4 kHz
  for (const double dt : {1e-3, 2.5e-4}) {
    SCOPED_TRACE(dt);
    const FirstImpact now = firstImpact(HingeStopModel::Speculative, dt);
    const FirstImpact before = firstImpact(HingeStopModel::BulletJointLimit, dt);
    std::printf(
        "dt %.2g s, approach %.3f rad/s: overshoot %.3g rad (Bullet's limit) vs %.3g; "
        "rebound %.3f rad/s (restitution %.3f) vs %.3f rad/s; identical for %d steps\n",
        dt, before.approach_rate_rad_s, before.overshoot_rad, now.overshoot_rad,
        before.rebound_rate_rad_s, before.rebound_rate_rad_s / before.approach_rate_rad_s,
        now.rebound_rate_rad_s, before.identical_steps);
    // THEN up to the step that reaches the stop the two are the same bit for bit ...
    EXPECT_GE(before.identical_steps, static_cast<int>(0.9 * (kStop - 0.6) / 6.0 / dt));
    // ... the speculative stop ends that step on the stop, Bullet's limit passes it by up to
    // the approach rate times dt (the integrator's error; it shrinks with dt) ...
    EXPECT_LT(now.overshoot_rad, 1e-12);
    EXPECT_LE(before.overshoot_rad, 1.05 * before.approach_rate_rad_s * dt);
    // ... and after it the speculative stop's rod leaves the stop only as gravity swings it back
    // (at most g / l_c of angular acceleration, l_c = 0.183 m, over the 4 steps since it
    // stopped), while Bullet's rebounds with a restitution of 0 to 0.2 (its error reduction
    // pushing the overshoot back out): the whole difference of the two models.
    const double gravity_bound = 4 * dt * 9.81 / 0.183;
    EXPECT_LT(std::abs(now.rebound_rate_rad_s), gravity_bound);
    EXPECT_GT(before.rebound_rate_rad_s, gravity_bound);
    EXPECT_LE(before.rebound_rate_rad_s, 0.21 * before.approach_rate_rad_s);
  }
}

}  // namespace
}  // namespace slungsim
