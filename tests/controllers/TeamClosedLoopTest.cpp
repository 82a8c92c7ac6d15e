// The cooperative law in closed loop with an independent model written here: a point-mass
// payload and N point-mass vehicles on rigid massless links (tensions from the constraint
// accelerations, Baumgarte-stabilised), integrated with RK4 at 1 ms. The attitude loop is taken
// as ideal: each vehicle's force is the law's thrust vector f_i, held over the 4 ms control
// period. A step in the payload reference must converge, with every line taut throughout.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "controllers/CooperativeGeometricTeam.hpp"
#include "controllers/TeamFixtures.hpp"

namespace slungsim {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

struct State {
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> x, v;
};

struct PointMassTeam {
  double m0 = 0.3, g = 9.81;
  std::vector<double> m, L;
  std::vector<Eigen::Vector3d> f;  ///< held forces

  /// Tensions T_i >= 0 expected: the links keep |x0 - x_i| = L_i, with c = (l^2 - L^2)/2
  /// driven by c'' = -2 zeta w c' - w^2 c (w = 50 1/s) against drift.
  Eigen::VectorXd tensions(const State& s) const {
    const int n = static_cast<int>(m.size());
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d u = s.x0 - s.x[i], du = s.v0 - s.v[i];
      const double l = u.norm(), c = 0.5 * (l * l - L[i] * L[i]), c_dot = u.dot(du);
      const Eigen::Vector3d d = u / l;
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector3d dj = (s.x0 - s.x[j]).normalized();
        A(i, j) = d.dot(dj) / m0 + (i == j ? 1.0 / m[i] : 0.0);  // symmetric positive definite
      }
      // u . (a0 - a_i) = -|du|^2 - 2 zeta w c' - w^2 c (zeta = 1), with a0 - a_i written in the
      // tensions, divided by l = |u|.
      const double w = 50.0;
      b(i) = (du.squaredNorm() + 2.0 * w * c_dot + w * w * c - u.dot(f[i]) / m[i]) / l;
    }
    return A.ldlt().solve(b);
  }

  State derivative(const State& s, Eigen::VectorXd* T_out = nullptr) const {
    const Eigen::VectorXd T = tensions(s);
    if (T_out != nullptr) *T_out = T;
    State ds;
    ds.x0 = s.v0;
    ds.v0 = -g * kUp;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const Eigen::Vector3d d = (s.x0 - s.x[i]).normalized();
      ds.v0 -= T(i) * d / m0;
      ds.x.push_back(s.v[i]);
      ds.v.push_back((f[i] + T(i) * d) / m[i] - g * kUp);
    }
    return ds;
  }
};

State axpy(const State& s, double h, const State& k) {
  State out = s;
  out.x0 += h * k.x0;
  out.v0 += h * k.v0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    out.x[i] += h * k.x[i];
    out.v[i] += h * k.v[i];
  }
  return out;
}

State rk4(const PointMassTeam& model, const State& s, double h) {
  const State k1 = model.derivative(s);
  const State k2 = model.derivative(axpy(s, h / 2, k1));
  const State k3 = model.derivative(axpy(s, h / 2, k2));
  const State k4 = model.derivative(axpy(s, h, k3));
  State out = s;
  out = axpy(out, h / 6, k1);
  out = axpy(out, h / 3, k2);
  out = axpy(out, h / 3, k3);
  return axpy(out, h / 6, k4);
}

struct Flight {
  double final_error_m = 0.0, final_speed_m_s = 0.0, min_tension_N = 1e9, peak_swing_rad = 0.0;
  double settle_s = -1.0;  ///< last time the payload was more than 2 cm from the reference
  double final_line_cos = 0.0;
  double final_shift_m = 0.0;  ///< |k_s int(sigma)| at the end
};

/// n vehicles at rest around a point mass at the origin, their unit lines leaning out by `splay`
/// at the angles 2 pi i / n (where the law's splay puts them).
State splayedAtRest(std::size_t n, double splay) {
  State s;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const Eigen::Vector3d d =
        -(std::cos(splay) * kUp + std::sin(splay) * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    s.x.push_back(s.x0 - d);
    s.v.push_back(Eigen::Vector3d::Zero());
  }
  return s;
}

/// What the law sees of the model state (the true state; T: the line tensions).
TeamPayloadState observe(const State& s, const Eigen::VectorXd& T, double t_s,
                         std::vector<Observation>& vehicles) {
  const std::size_t n = s.x.size();
  TeamPayloadState payload =
      test::restingPayload(s.x0, Eigen::Quaterniond::Identity(), std::vector<Eigen::Vector3d>(n));
  payload.t_s = t_s;
  payload.v_W = s.v0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d u = s.x0 - s.x[i], du = s.v0 - s.v[i];
    const Eigen::Vector3d d = u.normalized();
    payload.line_dir_W[i] = d;
    payload.line_dir_rate_W[i] = (du - d * d.dot(du)) / u.norm();
    payload.line_tension_N[i] = T(static_cast<int>(i));
    vehicles[i].p_W = s.x[i];
    vehicles[i].v_W = s.v[i];
  }
  return payload;
}

/// The payload reference: a step to (1, 0.5, 0.5) m at t = 0, or (abrupt stop) 1 m/s along x
/// for 3 s (the team starts cruising at that speed), then held at x = 3 m.
Reference referenceAt(bool abrupt_stop, double t_s) {
  Reference ref;
  if (!abrupt_stop) {
    ref.p_W = {1.0, 0.5, 0.5};
  } else if (t_s < 3.0) {
    ref.p_W = {t_s, 0.0, 0.0};
    ref.v_W = {1.0, 0.0, 0.0};
  } else {
    ref.p_W = {3.0, 0.0, 0.0};
  }
  return ref;
}

/// Three vehicles hold a point mass on 1 m lines splayed 0.3 rad, at rest at the origin, and
/// fly referenceAt(abrupt_stop, t) for 20 s. For the abrupt stop, the swing is measured after
/// the stop.
Flight fly(double swing_feedback_m_s_rad, bool abrupt_stop) {
  const std::size_t n = 3;
  const double splay = 0.3;
  PointMassTeam model;
  model.m.assign(n, 0.6);
  model.L.assign(n, 1.0);
  model.f.assign(n, Eigen::Vector3d::Zero());
  const TeamPlantModel plant =
      test::teamPlant(std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()), model.m0,
                      Eigen::Matrix3d::Identity() * 1e-3, 1.0, 0.0);
  CooperativeGeometricGains gains;
  gains.splay_angle_rad = splay;
  gains.swing_feedback_m_s_rad = swing_feedback_m_s_rad;
  CooperativeGeometricTeam law(plant, gains);
  State s = splayedAtRest(n, splay);
  if (abrupt_stop) {  // already cruising with the reference: only the stop is abrupt
    s.v0 = referenceAt(true, 0.0).v_W;
    for (Eigen::Vector3d& v : s.v) v = s.v0;
  }
  Reference ref;
  Flight out;
  std::vector<Observation> obs(n);
  std::vector<Command> commands(n);
  const int ticks = 5000;  // 20 s of 4 ms control periods
  for (int k = 0; k < ticks; ++k) {
    Eigen::VectorXd T;
    (void)model.derivative(s, &T);
    const TeamPayloadState payload = observe(s, T, 0.004 * k, obs);
    ref = referenceAt(abrupt_stop, 0.004 * k);
    law.update(obs, payload, ref, commands);
    model.f = law.lastThrustVectors_W_N();
    (void)model.derivative(s, &T);  // the tensions under the new forces
    out.min_tension_N = std::min(out.min_tension_N, T.minCoeff());
    if (!abrupt_stop || k * 0.004 >= 3.0) {
      out.peak_swing_rad = std::max(out.peak_swing_rad, law.lastSwing_rad().norm());
    }
    if ((s.x0 - ref.p_W).norm() > 0.02) out.settle_s = 0.004 * (k + 1);
    for (int sub = 0; sub < 4; ++sub) s = rk4(model, s, 0.001);
  }
  // Like the paper's x_d = x_ref + k_alpha int(alpha), the swing feedback leaves the target
  // shifted by k_s int(sigma): the payload converges to that.
  out.final_error_m = (s.x0 - ref.p_W - swing_feedback_m_s_rad * law.swingIntegral_rad_s()).norm();
  out.final_shift_m = (swing_feedback_m_s_rad * law.swingIntegral_rad_s()).norm();
  out.final_speed_m_s = s.v0.norm();
  out.final_line_cos = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    out.final_line_cos = std::min(out.final_line_cos, (s.x[i] - s.x0).normalized().dot(kUp));
  }
  return out;
}

TEST(TeamClosedLoop, AStepInThePayloadReferenceConverges) {
  // The law is exact for this plant at rest (statics tests), so the error must go to zero, not
  // to a bias: the payload loop's double pole at -2 1/s alone leaves (1 + 2t) e^{-2t} of the
  // 1.22 m step after 20 s, 2e-16 m; measured with the coupled loops: 5e-12 m. The bound 1e-6 m
  // (and 1e-6 m/s) leaves room for the coupling on other platforms, while a wrong feed-forward
  // or a sign error leaves millimetres or diverges. Lines: back at the splay angle.
  for (double k_s : {0.0, 0.5}) {
    const Flight f = fly(k_s, /*abrupt_stop=*/false);
    EXPECT_LT(f.final_error_m, 1e-6) << "k_s = " << k_s;
    EXPECT_LT(f.final_speed_m_s, 1e-6) << "k_s = " << k_s;
    EXPECT_GT(f.min_tension_N, 0.0) << "a line went slack (the rigid links pushed)";
    EXPECT_NEAR(f.final_line_cos, std::cos(0.3), 1e-6);
    std::printf(
        "[ measured ] k_s = %.1f: settle (2 cm) %.3f s, peak swing %.4f rad, "
        "min tension %.3f N, final error %.2e m\n",
        k_s, f.settle_s, f.peak_swing_rad, f.min_tension_N, f.final_error_m);
  }
}

}  // namespace
}  // namespace slungsim

namespace slungsim {
namespace {

TEST(TeamClosedLoop, AnAbruptStopSettlesWithAndWithoutSwingFeedback) {
  // The paper's manoeuvre for the team: 1 m/s for 3 s, then the reference stops dead. Both
  // variants must come to rest at the (shifted, for k_s > 0) target with every line taut; the
  // swing after the stop is measured (printed) for the comparison the issue asks for.
  for (double k_s : {0.0, 0.5}) {
    const Flight f = fly(k_s, /*abrupt_stop=*/true);
    EXPECT_LT(f.final_error_m, 1e-6) << "k_s = " << k_s;
    EXPECT_LT(f.final_speed_m_s, 1e-6) << "k_s = " << k_s;
    EXPECT_GT(f.min_tension_N, 0.0);
    std::printf(
        "[ measured ] abrupt stop, k_s = %.1f: last 2 cm from the reference %.3f s, "
        "peak swing after the stop %.4f rad, final shift %.2e m\n",
        k_s, f.settle_s, f.peak_swing_rad, f.final_shift_m);
  }
}

}  // namespace
}  // namespace slungsim
