// The waypoints reference (worlds/WaypointReference.hpp): the minimum-jerk spline through timed
// waypoints, checked against closed forms, its own derivatives and an independent quintic
// Hermite model of the same path (its segments rebuilt here from a 6 x 6 solve).

#include "worlds/WaypointReference.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

namespace slungsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Four segments of uneven length (0.7 s to 3 s), a turn in every axis, starting after t = 0.
std::vector<Waypoint> unevenWaypoints() {
  return {{0.5, {0, 0, 5}, 0.0},
          {2.0, {3, 1, 5}, 0.5},
          {2.7, {4, -1, 6}, 0.5},
          {5.7, {1, 2, 4.5}, -1.0},
          {7.0, {2, 2, 5}, 0.0}};
}

/// Largest |p_i - p_j| over the waypoints: the scale of the positions and of the coefficients.
double positionSpan(const std::vector<Waypoint>& w) {
  double span = 0;
  for (const Waypoint& a : w) {
    for (const Waypoint& b : w) span = std::max(span, (a.position_W_m - b.position_W_m).norm());
  }
  return span;
}

double shortestSegment(const std::vector<Waypoint>& w) {
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < w.size(); ++k) h = std::min(h, w[k + 1].t_s - w[k].t_s);
  return h;
}

double before(double t) {
  return std::nextafter(t, -std::numeric_limits<double>::infinity());
}

/// One axis of one segment, independently of the code under test: the quintic in s = t - t_0
/// with the given end values, from the 6 x 6 system of p, p', p'' at s = 0 and s = h.
struct Quintic {
  Eigen::Matrix<double, 6, 1> c;  ///< p(s) = sum c_k s^k
  double h;
  Quintic(double p0, double v0, double a0, double p1, double v1, double a1, double h_s) : h(h_s) {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    for (int k = 0; k < 6; ++k) {
      m(0, k) = k == 0 ? 1 : 0;
      m(1, k) = k == 1 ? 1 : 0;
      m(2, k) = k == 2 ? 2 : 0;
      m(3, k) = std::pow(h, k);
      m(4, k) = k >= 1 ? k * std::pow(h, k - 1) : 0;
      m(5, k) = k >= 2 ? k * (k - 1) * std::pow(h, k - 2) : 0;
    }
    Eigen::Matrix<double, 6, 1> b;
    b << p0, v0, a0, p1, v1, a1;
    c = m.fullPivLu().solve(b);
  }
  double position(double s) const {
    double p = 0;
    for (int k = 5; k >= 0; --k) p = p * s + c[k];
    return p;
  }
  double jerk(double s) const { return 6 * c[3] + 24 * c[4] * s + 60 * c[5] * s * s; }
  /// int_0^h jerk^2: jerk^2 has degree 4, which 3-point Gauss-Legendre integrates exactly.
  double jerkSquaredIntegral() const {
    const double x = std::sqrt(0.6);
    const double nodes[3] = {-x, 0, x}, weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    double sum = 0;
    for (int i = 0; i < 3; ++i) sum += weights[i] * std::pow(jerk(0.5 * h * (nodes[i] + 1)), 2);
    return 0.5 * h * sum;
  }
  /// Upper bounds of |p|, |p'|, |p'''| and |p''''| on [0, h] from the coefficients.
  double positionBound() const {
    double b = 0;
    for (int k = 0; k < 6; ++k) b += std::abs(c[k]) * std::pow(h, k);
    return b;
  }
  double velocityBound() const {
    double b = 0;
    for (int k = 1; k < 6; ++k) b += k * std::abs(c[k]) * std::pow(h, k - 1);
    return b;
  }
  double jerkBound() const {
    return 6 * std::abs(c[3]) + 24 * std::abs(c[4]) * h + 60 * std::abs(c[5]) * h * h;
  }
  double snapBound() const { return 24 * std::abs(c[4]) + 120 * std::abs(c[5]) * h; }
};

/// The path through `w` with the velocities and accelerations `v`, `a` at the waypoints, as
/// independent quintics: one per segment and axis.
std::vector<std::array<Quintic, 3>> hermitePath(const std::vector<Waypoint>& w,
                                                const std::vector<Eigen::Vector3d>& v,
                                                const std::vector<Eigen::Vector3d>& a) {
  std::vector<std::array<Quintic, 3>> out;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double h = w[k + 1].t_s - w[k].t_s;
    auto axis = [&](int i) {
      return Quintic(w[k].position_W_m[i], v[k][i], a[k][i], w[k + 1].position_W_m[i], v[k + 1][i],
                     a[k + 1][i], h);
    };
    out.push_back({axis(0), axis(1), axis(2)});
  }
  return out;
}

double jerkCost(const std::vector<std::array<Quintic, 3>>& path) {
  double cost = 0;
  for (const auto& segment : path) {
    for (const Quintic& q : segment) cost += q.jerkSquaredIntegral();
  }
  return cost;
}

TEST(WaypointReference, PassesThroughEveryWaypointAtItsTime) {
  // GIVEN five waypoints at uneven times
  const std::vector<Waypoint> w = unevenWaypoints();
  const WaypointReference ref(w);
  // THEN at each waypoint's time the reference is that waypoint (position and yaw): exactly, as
  //      the segment starting there is evaluated at tau = 0 (the last is held); 1e-12 m allows
  //      nothing but that
  for (const Waypoint& p : w) {
    const Reference r = ref.at(p.t_s);
    EXPECT_LE((r.p_W - p.position_W_m).norm(), 1e-12) << "t = " << p.t_s;
    EXPECT_NEAR(r.yaw_rad, p.yaw_rad, 1e-12) << "t = " << p.t_s;
  }
  // ... and the segment ending there reaches it too: the left limit differs from the waypoint by
  //     the rounding of summing six coefficients of order |dp| (c_5 = 6 dp - ...: tens of |dp|),
  //     a few hundred eps of the span; 1e-12 m is 1e-12 / (6 m * 2.2e-16) ~ 750 eps of it
  for (std::size_t i = 1; i < w.size(); ++i) {
    EXPECT_LE((ref.at(before(w[i].t_s)).p_W - w[i].position_W_m).norm(), 1e-12) << "i = " << i;
  }
}

TEST(WaypointReference, VelocityAndAccelerationAreContinuousAtInteriorWaypoints) {
  // GIVEN five waypoints at uneven times
  const std::vector<Waypoint> w = unevenWaypoints();
  const WaypointReference ref(w);
  // THEN v and a just before each interior waypoint (the previous segment at tau = 1 - 1 ulp)
  //      equal those at it (the next segment at tau = 0). One ulp of t moves v by a dt < 1e-15;
  //      the rest is evaluation rounding, ~100 eps |dp| / h^d with |dp| <= span, h >= h_min; the
  //      bound below is 1e-11 / 100 eps ~ 450 times that. A spline that is only C1 (a jumps)
  //      or only C0 (v jumps) misses it by O(|dp| / h^2) ~ 10 m/s^2 here.
  const double span = positionSpan(w), h = shortestSegment(w);
  const double tol_v = 1e-11 * span / h, tol_a = 1e-11 * span / (h * h);
  bool moving = false;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Reference left = ref.at(before(w[i].t_s)), right = ref.at(w[i].t_s);
    EXPECT_LE((left.v_W - right.v_W).norm(), tol_v) << "i = " << i;
    EXPECT_LE((left.a_W - right.a_W).norm(), tol_a) << "i = " << i;
    moving = moving || right.v_W.norm() > 0.1;  // the waypoints are flown through, not stopped at
  }
  EXPECT_TRUE(moving);
}

TEST(WaypointReference, StartsAndEndsAtRestAndHoldsTheEndsOutside) {
  const std::vector<Waypoint> w = unevenWaypoints();
  const WaypointReference ref(w);
  const double span = positionSpan(w), h = shortestSegment(w);
  // THEN at the first waypoint v = a = 0 exactly (c_1 = c_2 = 0), just before the last they are
  //      0 up to evaluation rounding (as in the continuity test)
  EXPECT_EQ(ref.at(w.front().t_s).v_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(ref.at(w.front().t_s).a_W, Eigen::Vector3d::Zero());
  EXPECT_LE(ref.at(before(w.back().t_s)).v_W.norm(), 1e-11 * span / h);
  EXPECT_LE(ref.at(before(w.back().t_s)).a_W.norm(), 1e-11 * span / (h * h));
  // ... before the first waypoint it holds the first, after the last the last, at rest
  for (double t : {-5.0, 0.0, 0.25, before(0.5)}) {
    const Reference r = ref.at(t);
    EXPECT_EQ(r.p_W, w.front().position_W_m) << t;
    EXPECT_EQ(r.v_W, Eigen::Vector3d::Zero()) << t;
    EXPECT_EQ(r.a_W, Eigen::Vector3d::Zero()) << t;
    EXPECT_EQ(r.yaw_rad, w.front().yaw_rad) << t;
  }
  for (double t : {7.0, 7.5, 1e6}) {
    const Reference r = ref.at(t);
    EXPECT_EQ(r.p_W, w.back().position_W_m) << t;
    EXPECT_EQ(r.v_W, Eigen::Vector3d::Zero()) << t;
    EXPECT_EQ(r.a_W, Eigen::Vector3d::Zero()) << t;
    EXPECT_EQ(r.yaw_rad, w.back().yaw_rad) << t;
  }
  // ... and a smooth spline has no abrupt change for the metrics
  EXPECT_TRUE(ref.abruptChangeTimes_s(100.0, 0.01).empty());
}

/// The reference's velocities and accelerations at the waypoints.
void knotDerivatives(const WaypointReference& ref, const std::vector<Waypoint>& w,
                     std::vector<Eigen::Vector3d>& v, std::vector<Eigen::Vector3d>& a) {
  v.clear();
  a.clear();
  for (const Waypoint& p : w) {
    v.push_back(ref.at(p.t_s).v_W);
    a.push_back(ref.at(p.t_s).a_W);
  }
}

TEST(WaypointReference, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  const std::vector<Waypoint> w = unevenWaypoints();
  const WaypointReference ref(w);
  std::vector<Eigen::Vector3d> v, a;
  knotDerivatives(ref, w, v, a);
  const auto path = hermitePath(w, v, a);
  double jerk = 0, snap = 0, p_max = 0, v_max = 0;
  for (const auto& segment : path) {
    for (const Quintic& q : segment) {
      jerk = std::max(jerk, q.jerkBound());
      snap = std::max(snap, q.snapBound());
      p_max = std::max(p_max, q.positionBound());
      v_max = std::max(v_max, q.velocityBound());
    }
  }
  // Central differences with step d: (f(t + d) - f(t - d)) / 2d = f' + d^2 / 6 f''' (some point),
  // so v is off by <= d^2 / 6 |p'''|max and a by <= d^2 / 6 |p''''|max (the spline is C4 inside
  // [t_0, t_N], so the bound holds across waypoints too), plus the rounding of the two values,
  // two values, each a few (<= 8) ulp of |f|max, over 2d. Per axis, so per component.
  const double d = 1e-4;
  const double tol_v = d * d / 6 * jerk + 8 * kEps * p_max / d;
  const double tol_a = d * d / 6 * snap + 8 * kEps * v_max / d;
  const double t0 = w.front().t_s + d, t1 = w.back().t_s - d;
  for (int i = 0; i <= 400; ++i) {
    const double t = t0 + (t1 - t0) * i / 400.0;
    const Reference r = ref.at(t), ahead = ref.at(t + d), behind = ref.at(t - d);
    const Eigen::Vector3d dp = (ahead.p_W - behind.p_W) / (2 * d);
    const Eigen::Vector3d dv = (ahead.v_W - behind.v_W) / (2 * d);
    EXPECT_LE((r.v_W - dp).cwiseAbs().maxCoeff(), tol_v) << "t = " << t;
    EXPECT_LE((r.a_W - dv).cwiseAbs().maxCoeff(), tol_a) << "t = " << t;
  }
  // ... and inside each segment the position is the independent quintic of its end values
  for (std::size_t k = 0; k < path.size(); ++k) {
    for (double f : {0.25, 0.5, 0.9}) {
      const double s = f * path[k][0].h;
      const Eigen::Vector3d p = ref.at(w[k].t_s + s).p_W;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], path[k][i].position(s), 1e-10 * p_max);
    }
  }
  ASSERT_GT(jerk, 0);  // a moving path: the bounds above are not trivially zero
}

TEST(WaypointReference, OneSegmentAtRestAtBothEndsIsTheClosedForm) {
  // GIVEN two waypoints: 4 s from (1, 2, 3) to (4, -2, 3)
  const Eigen::Vector3d p0(1, 2, 3), p1(4, -2, 3), dp = p1 - p0;
  const double t0 = 1.0, h = 4.0;
  const WaypointReference ref({{t0, p0, 0.0}, {t0 + h, p1, 1.0}});
  // THEN p = p0 + dp (10 tau^3 - 15 tau^4 + 6 tau^5) and its derivatives, yaw along the same
  //      profile; the closed form is evaluated here in another arrangement, so the two differ by
  //      rounding: a few eps of |dp| / h^d (1e-12 is thousands of eps)
  for (int i = 0; i <= 40; ++i) {
    const double tau = i / 40.0, t = t0 + tau * h;
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    const double ds = 30 * std::pow(tau, 2) - 60 * std::pow(tau, 3) + 30 * std::pow(tau, 4);
    const double dds = 60 * tau - 180 * std::pow(tau, 2) + 120 * std::pow(tau, 3);
    const Reference r = ref.at(t);
    EXPECT_LE((r.p_W - (p0 + dp * s)).norm(), 1e-12) << tau;
    EXPECT_LE((r.v_W - dp * ds / h).norm(), 1e-12) << tau;
    EXPECT_LE((r.a_W - dp * dds / (h * h)).norm(), 1e-12) << tau;
    EXPECT_NEAR(r.yaw_rad, s, 1e-12) << tau;
  }
}

TEST(WaypointReference, HasTheLeastIntegratedSquaredJerkOfAllSuchPaths) {
  // GIVEN the spline's velocities and accelerations at the waypoints, rebuilt as independent
  //       quintics (same path: checked in VelocityAndAccelerationAreTheDerivativesOfPosition)
  const std::vector<Waypoint> w = unevenWaypoints();
  const WaypointReference ref(w);
  std::vector<Eigen::Vector3d> v, a;
  knotDerivatives(ref, w, v, a);
  const double cost = jerkCost(hermitePath(w, v, a));
  // THEN changing any interior velocity or acceleration component, either way, costs more jerk:
  //      the cost is a positive quadratic in them, so at the minimum a step delta raises it by
  //      delta^2 H > 0; away from it, one of the two signs would lower it by |g| delta. The step
  //      (1 % of the scale) makes delta^2 H about 1e-4 of the cost, far above its rounding (1e-15)
  const double span = positionSpan(w), h = shortestSegment(w);
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        std::vector<Eigen::Vector3d> v2 = v, a2 = a;
        v2[i][axis] += sign * 0.01 * span / h;
        EXPECT_GT(jerkCost(hermitePath(w, v2, a)), cost) << "v, waypoint " << i;
        a2[i][axis] += sign * 0.01 * span / (h * h);
        EXPECT_GT(jerkCost(hermitePath(w, v, a2)), cost) << "a, waypoint " << i;
      }
    }
  }
  // ... and stopping at every waypoint (one rest-to-rest segment each) costs more still
  const std::vector<Eigen::Vector3d> rest(w.size(), Eigen::Vector3d::Zero());
  EXPECT_GT(jerkCost(hermitePath(w, rest, rest)), 1.1 * cost);
}

TEST(WaypointReference, OneWaypointIsASetpoint) {
  const WaypointReference ref({{2.0, {1, 2, 3}, 0.3}});
  for (double t : {0.0, 2.0, 10.0}) {
    EXPECT_EQ(ref.at(t).p_W, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(ref.at(t).v_W, Eigen::Vector3d::Zero());
    EXPECT_EQ(ref.at(t).yaw_rad, 0.3);
  }
}

TEST(WaypointReference, SegmentsOfVeryDifferentLengthStaySmooth) {
  // GIVEN a 1 ms segment between 100 s ones (the equations are scaled per waypoint)
  const std::vector<Waypoint> w = {
      {0, {0, 0, 0}, 0}, {100, {10, 0, 0}, 0}, {100.001, {10.001, 0, 0}, 0}, {200, {0, 0, 0}, 0}};
  const WaypointReference ref(w);
  // THEN it still passes through every waypoint with v and a continuous (tolerances as above,
  //      from the span and the shortest segment)
  const double span = positionSpan(w), h = shortestSegment(w);
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Reference left = ref.at(before(w[i].t_s)), right = ref.at(w[i].t_s);
    EXPECT_LE((right.p_W - w[i].position_W_m).norm(), 1e-12);
    EXPECT_LE((left.p_W - right.p_W).norm(), 1e-11 * span);
    EXPECT_LE((left.v_W - right.v_W).norm(), 1e-11 * span / h);
    EXPECT_LE((left.a_W - right.a_W).norm(), 1e-11 * span / (h * h));
  }
}

TEST(WaypointReference, RejectsBadWaypoints) {
  const double inf = std::numeric_limits<double>::infinity();
  auto message = [](std::vector<Waypoint> w) -> std::string {
    try {
      WaypointReference ref(std::move(w));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message({}), "reference.waypoints: expected at least one waypoint");
  EXPECT_EQ(message({{-1, {0, 0, 0}, 0}}), "reference.waypoints[0].t_s must be >= 0");
  EXPECT_EQ(message({{0, {0, 0, 0}, 0}, {inf, {0, 0, 0}, 0}}),
            "reference.waypoints[1].t_s must be finite");
  EXPECT_EQ(message({{0, {0, 0, 0}, 0}, {2, {1, 0, 0}, 0}, {2, {2, 0, 0}, 0}}),
            "reference.waypoints[2].t_s must be after the previous waypoint's");
  EXPECT_EQ(message({{0, {0, 0, 0}, 0}, {1, {0, std::nan(""), 0}, 0}}),
            "reference.waypoints[1]: position and yaw must be finite");
}

}  // namespace
}  // namespace slungsim
