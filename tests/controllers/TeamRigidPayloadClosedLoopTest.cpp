// The cooperative law in closed loop with an independent rigid-body model written here: RotorTM's
// triangular plate (a rigid body with its inertia) held by three point-mass vehicles on rigid
// massless links to its attachments. Tensions from the constraint accelerations (affine in the
// tensions, so solved from N + 1 evaluations; Baumgarte-stabilised), RK4 at 1 ms, attitude
// loops ideal (each vehicle's force is the law's thrust vector, held for the 4 ms period). A
// step in position and yaw must converge with the plate level, at the reference yaw, every line
// taut. This exercises the moment half of the law (attitude errors, distribution of M).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "controllers/CooperativeGeometricTeam.hpp"
#include "controllers/TeamFixtures.hpp"

namespace slungsim {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

struct Body {
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero();
  Eigen::Vector4d q{0.0, 0.0, 0.0, 1.0};        ///< (x, y, z, w) coefficients of q_WP
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  ///< payload frame
  std::vector<Eigen::Vector3d> x, v;
  std::vector<Eigen::Vector4d> qv;  ///< vehicle attitudes q_WB (used with attitude dynamics)
  std::vector<Eigen::Vector3d> wv;  ///< vehicle body rates [rad/s]

  Eigen::Matrix3d R() const { return Eigen::Quaterniond(q).normalized().toRotationMatrix(); }
};

struct PlateTeam {
  TeamPlantModel plant = test::trianglePlate(0.0);
  double m_i = 0.6, g = 9.81;
  std::vector<Eigen::Vector3d> f = std::vector<Eigen::Vector3d>(3, Eigen::Vector3d::Zero());
  /// false: each vehicle's force is the law's thrust vector f_i (ideal attitude); true: each
  /// vehicle is a rigid body turned by its commanded torques, its thrust thrust_N along its z.
  bool attitude_dynamics = false;
  std::vector<Command> held = std::vector<Command>(3);

  Eigen::Vector3d vehicleForce(const Body& s, std::size_t i) const {
    if (!attitude_dynamics) return f[i];
    return held[i].thrust_N * Eigen::Quaterniond(s.qv[i]).normalized().toRotationMatrix().col(2);
  }

  struct Rates {
    Eigen::Vector3d a0, w_dot;
    std::vector<Eigen::Vector3d> a;
    Eigen::VectorXd residual;  ///< the constraint accelerations' error, per line
  };

  /// Accelerations for given tensions T, and how far they miss c'' = -2 w c' - w^2 c.
  Rates rates(const Body& s, const Eigen::VectorXd& T) const {
    const Eigen::Matrix3d R = s.R();
    const Eigen::Matrix3d& J = plant.payload_inertia_P_kgm2;
    const std::size_t n = s.x.size();
    Rates out;
    Eigen::Vector3d F = -plant.payload_mass_kg * g * kUp, tau_P = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> d(n);
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = (s.x0 + R * plant.attachment_P_m[i] - s.x[i]).normalized();
      F -= T(i) * d[i];
      tau_P += plant.attachment_P_m[i].cross(R.transpose() * (-T(i) * d[i]));
    }
    out.a0 = F / plant.payload_mass_kg;
    out.w_dot = J.ldlt().solve(tau_P - s.w.cross(J * s.w));
    out.residual.resize(static_cast<int>(n));
    const double w_b = 50.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d& a_P = plant.attachment_P_m[i];
      out.a.push_back((vehicleForce(s, i) + T(i) * d[i]) / m_i - g * kUp);
      const Eigen::Vector3d u = s.x0 + R * a_P - s.x[i];
      const Eigen::Vector3d du = s.v0 + R * s.w.cross(a_P) - s.v[i];
      const Eigen::Vector3d a_att = out.a0 + R * (out.w_dot.cross(a_P) + s.w.cross(s.w.cross(a_P)));
      const double c = 0.5 * (u.squaredNorm() - 0.25), c_dot = u.dot(du);  // L = 0.5 m
      out.residual(i) =
          u.dot(a_att - out.a[i]) + du.squaredNorm() + 2 * w_b * c_dot + w_b * w_b * c;
    }
    return out;
  }

  /// The tensions that zero the residual (it is affine in T).
  Eigen::VectorXd tensions(const Body& s) const {
    const int n = static_cast<int>(s.x.size());
    const Eigen::VectorXd r0 = rates(s, Eigen::VectorXd::Zero(n)).residual;
    Eigen::MatrixXd A(n, n);
    for (int j = 0; j < n; ++j) A.col(j) = rates(s, Eigen::VectorXd::Unit(n, j)).residual - r0;
    return A.partialPivLu().solve(-r0);
  }

  Body derivative(const Body& s) const {
    const Rates r = rates(s, tensions(s));
    Body ds;
    ds.x0 = s.v0;
    ds.v0 = r.a0;
    const Eigen::Quaterniond q(s.q), w(0.0, s.w.x(), s.w.y(), s.w.z());
    ds.q = 0.5 * (q * w).coeffs();
    ds.w = r.w_dot;
    ds.x = s.v;
    ds.v = r.a;
    for (std::size_t i = 0; i < s.qv.size(); ++i) {
      const Eigen::Vector3d J = plant.vehicles[i].inertia_B_kgm2, wb = s.wv[i];
      const Eigen::Quaterniond qb(s.qv[i]), wq(0.0, wb.x(), wb.y(), wb.z());
      ds.qv.push_back(0.5 * (qb * wq).coeffs());
      ds.wv.push_back((held[i].torque_B_Nm - wb.cross(J.cwiseProduct(wb))).cwiseQuotient(J));
    }
    return ds;
  }
};

Body axpy(const Body& s, double h, const Body& k) {
  Body out = s;
  out.x0 += h * k.x0;
  out.v0 += h * k.v0;
  out.q += h * k.q;
  out.w += h * k.w;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    out.x[i] += h * k.x[i];
    out.v[i] += h * k.v[i];
  }
  for (std::size_t i = 0; i < s.qv.size(); ++i) {
    out.qv[i] += h * k.qv[i];
    out.wv[i] += h * k.wv[i];
  }
  return out;
}

Body rk4(const PlateTeam& m, const Body& s, double h) {
  const Body k1 = m.derivative(s), k2 = m.derivative(axpy(s, h / 2, k1));
  const Body k3 = m.derivative(axpy(s, h / 2, k2)), k4 = m.derivative(axpy(s, h, k3));
  Body out = axpy(axpy(axpy(axpy(s, h / 6, k1), h / 3, k2), h / 3, k3), h / 6, k4);
  out.q.normalize();
  for (Eigen::Vector4d& q : out.qv) q.normalize();
  return out;
}

TeamPayloadState observe(const PlateTeam& m, const Body& s, std::vector<Observation>& vehicles) {
  const Eigen::Matrix3d R = s.R();
  const Eigen::VectorXd T = m.tensions(s);
  TeamPayloadState p = test::restingPayload(s.x0, Eigen::Quaterniond(s.q).normalized(),
                                            std::vector<Eigen::Vector3d>(s.x.size()));
  p.v_W = s.v0;
  p.w_P = s.w;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const Eigen::Vector3d& a_P = m.plant.attachment_P_m[i];
    const Eigen::Vector3d u = s.x0 + R * a_P - s.x[i];
    const Eigen::Vector3d du = s.v0 + R * s.w.cross(a_P) - s.v[i];
    const Eigen::Vector3d d = u.normalized();
    p.line_dir_W[i] = d;
    p.line_dir_rate_W[i] = (du - d * d.dot(du)) / u.norm();
    p.line_tension_N[i] = T(static_cast<int>(i));
    vehicles[i].p_W = s.x[i];
    vehicles[i].v_W = s.v[i];
    vehicles[i].q_WB = Eigen::Quaterniond(s.qv[i]).normalized();
    vehicles[i].w_B = s.wv[i];
  }
  return p;
}

struct PlateFlight {
  double position_error_m = 0.0, attitude_error_rad = 0.0, rate_rad_s = 0.0, min_tension_N = 1e9;
  double worst_line_cos = 1.0;  ///< the least vertical line at the end (1 = plumb)
};

/// The plate, at rest on plumb lines below its three vehicles, steps to (1, -0.5, 0.3) m and
/// 0.5 rad of yaw; 20 s.
PlateFlight flyPlateStep(bool attitude_dynamics) {
  PlateTeam model;
  model.attitude_dynamics = attitude_dynamics;
  for (PlantModel& v : model.plant.vehicles) v.vehicle_mass_kg = model.m_i;
  CooperativeGeometricTeam law(model.plant, {});
  Body s;
  for (const Eigen::Vector3d& a : model.plant.attachment_P_m) {
    s.x.push_back(a + 0.5 * kUp);
    s.v.push_back(Eigen::Vector3d::Zero());
    s.qv.emplace_back(0.0, 0.0, 0.0, 1.0);
    s.wv.push_back(Eigen::Vector3d::Zero());
  }
  Reference ref;
  ref.p_W = {1.0, -0.5, 0.3};
  ref.yaw_rad = 0.5;
  std::vector<Observation> obs(3);
  std::vector<Command> commands(3);
  PlateFlight out;
  for (int k = 0; k < 5000; ++k) {  // 20 s of 4 ms control periods
    law.update(obs, observe(model, s, obs), ref, commands);
    model.f = law.lastThrustVectors_W_N();
    model.held = commands;
    out.min_tension_N = std::min(out.min_tension_N, model.tensions(s).minCoeff());
    for (int sub = 0; sub < 4; ++sub) s = rk4(model, s, 0.001);
  }
  const Eigen::Matrix3d R_d = Eigen::AngleAxisd(ref.yaw_rad, kUp).toRotationMatrix();
  out.position_error_m = (s.x0 - ref.p_W).norm();
  out.attitude_error_rad = Eigen::AngleAxisd(R_d.transpose() * s.R()).angle();
  out.rate_rad_s = s.w.norm();
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d att = s.x0 + s.R() * model.plant.attachment_P_m[i];
    out.worst_line_cos = std::min(out.worst_line_cos, (s.x[i] - att).normalized().dot(kUp));
  }
  return out;
}

TEST(TeamClosedLoop, TrianglePlateStepsInPositionAndYawAndEndsLevelAtTheReference) {
  // Ideal attitude (the force is f_i), then the vehicles as rigid bodies turned by the law's
  // torques with the thrust along their own z (the attitude PD and thrust_N = f . b3 in the loop).
  // As for the point mass (TeamClosedLoopTest): exact at rest, so no bias may remain (measured:
  // ideal 3e-12 m and 3e-14 rad, simulated attitude 6e-11 m and 3e-8 rad after 20 s); the
  // bounds leave room for the coupling on other platforms.
  for (bool attitude_dynamics : {false, true}) {
    const PlateFlight f = flyPlateStep(attitude_dynamics);
    std::printf(
        "[ measured ] plate (%s attitude): final error %.2e m, attitude error %.2e rad, "
        "min tension %.3f N\n",
        attitude_dynamics ? "simulated" : "ideal", f.position_error_m, f.attitude_error_rad,
        f.min_tension_N);
    EXPECT_LT(f.position_error_m, 1e-6) << attitude_dynamics;
    EXPECT_LT(f.attitude_error_rad, 1e-6) << attitude_dynamics;
    EXPECT_LT(f.rate_rad_s, 1e-6) << attitude_dynamics;
    EXPECT_GT(f.min_tension_N, 0.0) << attitude_dynamics;
    EXPECT_NEAR(f.worst_line_cos, 1.0, 1e-9) << "lines plumb at the end";
  }
}

}  // namespace
}  // namespace slungsim
