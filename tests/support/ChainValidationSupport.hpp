#pragma once
// Helpers for the chain and cable validation tests (tests/engine/ChainValidationTest.cpp,
// CableValidationTest.cpp), written without any engine physics:
//   - a "held" vehicle: so heavy (1e6 kg) that the payload's reaction moves it by ~1e-7 of the
//     payload's motion, with a force at its CoM that cancels the weight of everything;
//   - planar chain configurations written straight into the multibody's joint coordinates;
//   - the linearised planar N-pendulum (links = uniform rods with end point masses under a fixed
//     pivot), its mass and stiffness matrices from the Lagrangian, solved with Eigen;
//   - the period of a sampled signal from its zero crossings.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "engine/ForceField.hpp"
#include "engine/Params.hpp"
#include "engine/VehicleModel.hpp"

namespace slungsim::test {

constexpr double kHeldVehicleMass_kg = 1e6;

inline VehicleParams heldVehicle() {
  VehicleParams v;
  v.mass_kg = kHeldVehicleMass_kg;
  v.inertia_B_kgm2 = Eigen::Vector3d::Constant(1e6);
  return v;
}

/// The upward force at the vehicle's CoM that carries `carried_kg` (vehicle + payload) at g.
inline void holdVehicle(VehicleModel& model, double carried_kg, double g) {
  const BodyKinematics& k = model.kinematics();
  model.applyPointForces(
      {PointForce{vehicleBody(0), k.vehicles.front().p_W, Eigen::Vector3d(0, 0, carried_kg * g)}});
}

/// Writes a planar (world x-z) chain configuration into the joints of a chain model whose vehicle
/// is level and not turning: link i at the absolute angle theta[i] from the downward vertical,
/// positive toward +x (MODEL.md's alpha), turning at theta_dot[i]. A spherical joint's
/// quaternion (x, y, z, w) is the link frame relative to its parent's and its rates the relative
/// angular velocity in the link frame (SimState.hpp); a link whose -z axis points at angle a
/// toward +x is the parent frame turned by -a about y, so the joint turns by -(a_i - a_{i-1})
/// about y, and y is the same axis in both frames.
inline void setPlanarChain(VehicleModel& model, const std::vector<double>& theta,
                           const std::vector<double>& theta_dot) {
  MultibodyState s = model.state();
  ASSERT_EQ(s.joint_positions.size(), 4 * theta.size());
  ASSERT_EQ(s.joint_velocities.size(), 3 * theta.size());
  for (std::size_t i = 0; i < theta.size(); ++i) {
    const double rel = theta[i] - (i > 0 ? theta[i - 1] : 0.0);
    const double rel_rate = theta_dot[i] - (i > 0 ? theta_dot[i - 1] : 0.0);
    const double q[4] = {0.0, std::sin(-0.5 * rel), 0.0, std::cos(-0.5 * rel)};
    for (int c = 0; c < 4; ++c) s.joint_positions[4 * i + c] = q[c];
    const double qd[3] = {0.0, -rel_rate, 0.0};
    for (int c = 0; c < 3; ++c) s.joint_velocities[3 * i + c] = qd[c];
  }
  model.setState(s);
}

/// Absolute planar angles of the links (atan2 of their directions), top to bottom.
inline Eigen::VectorXd planarAngles(const BodyKinematics& k) {
  Eigen::VectorXd a(static_cast<Eigen::Index>(k.links.size()));
  for (std::size_t i = 0; i < k.links.size(); ++i) {
    a[static_cast<Eigen::Index>(i)] = std::atan2(k.links[i].dir_W.x(), -k.links[i].dir_W.z());
  }
  return a;
}

/// Small planar oscillations of a chain under a fixed pivot. Link i: length l_i, a uniform rod of
/// mass r_i and a point mass e_i at its lower end (the load added to the last). With absolute
/// angles theta, a point at s along link i sits at x = sum_{j<i} l_j theta_j + s theta_i and
/// z = -sum_{j<i} l_j cos theta_j - s cos theta_i, so to second order
///   T = 1/2 theta_dot' M theta_dot,  V = 1/2 theta' K theta + const,
///   M_jk = sum over mass of (dx/dtheta_j)(dx/dtheta_k) (+ the rods' own l^2/12 about their
///          centres, which the integral over s already contains),
///   K_jj = g (l_j * mass below link j + e_j l_j + r_j l_j / 2),  K diagonal,
/// and the modes solve K v = omega^2 M v.
struct ChainModes {
  Eigen::MatrixXd mass, stiffness;
  Eigen::VectorXd omega_rad_s;  ///< ascending
  Eigen::MatrixXd shapes;       ///< columns, M-normalised
};

inline ChainModes chainModes(const std::vector<ChainLink>& links, double load_kg, double g) {
  const int n = static_cast<int>(links.size());
  std::vector<double> l(n), e(n), r(n);
  for (int i = 0; i < n; ++i) {
    l[i] = links[i].length_m;
    e[i] = links[i].end_mass_kg + (i == n - 1 ? load_kg : 0.0);
    r[i] = links[i].line_mass_kg;
  }
  ChainModes m;
  m.mass = Eigen::MatrixXd::Zero(n, n);
  m.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    // Link i's rod: int_0^l (r/l) (dx/dtheta_j)(dx/dtheta_k) ds, with dx/dtheta_j = l_j (j < i)
    // or s (j = i); its end mass: l_j l_k for j, k <= i.
    for (int j = 0; j <= i; ++j) {
      for (int k = 0; k <= i; ++k) {
        double rod = 0.0;
        if (j < i && k < i) rod = r[i] * l[j] * l[k];
        if ((j < i) != (k < i)) rod = r[i] * l[j < i ? j : k] * l[i] / 2.0;
        if (j == i && k == i) rod = r[i] * l[i] * l[i] / 3.0;
        m.mass(j, k) += rod + e[i] * l[j] * l[k];
      }
    }
    double below = 0.0;
    for (int b = i + 1; b < n; ++b) below += r[b] + e[b];
    m.stiffness(i, i) = g * l[i] * (below + e[i] + r[i] / 2.0);
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(m.stiffness, m.mass);
  m.omega_rad_s = solver.eigenvalues().cwiseSqrt();
  m.shapes = solver.eigenvectors();
  return m;
}

/// Mean period of a uniformly sampled signal from its upward zero crossings (linear
/// interpolation between samples); 0 with fewer than two crossings.
inline double zeroCrossingPeriod_s(const std::vector<double>& signal, double dt_s,
                                   int* crossings_out = nullptr) {
  std::vector<double> t;
  for (std::size_t i = 1; i < signal.size(); ++i) {
    if (signal[i - 1] < 0 && signal[i] >= 0) {
      const double f = -signal[i - 1] / (signal[i] - signal[i - 1]);
      t.push_back((static_cast<double>(i - 1) + f) * dt_s);
    }
  }
  if (crossings_out) *crossings_out = static_cast<int>(t.size());
  if (t.size() < 2) return 0.0;
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

}  // namespace slungsim::test
