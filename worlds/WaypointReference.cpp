#include "worlds/WaypointReference.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {
namespace {

/// An end derivative of the quintic Hermite segment, in tau, as a combination of its end values
/// (dp = p_1 - p_0, V = v h, A = a h^2). From the coefficients
///   c3 = 10 dp - 6 V0 - 4 V1 - (3 A0 - A1) / 2, c4 = -15 dp + 8 V0 + 7 V1 + (3 A0 - 2 A1) / 2,
///   c5 = 6 dp - 3 V0 - 3 V1 - (A0 - A1) / 2:
/// jerk 6 c3 at tau = 0, 6 c3 + 24 c4 + 60 c5 at 1; snap 24 c4 at 0, 24 c4 + 120 c5 at 1.
struct EndRow {
  double dp, v0, a0, v1, a1;
};
constexpr EndRow kJerkAtStart{60, -36, -9, -24, 3};
constexpr EndRow kJerkAtEnd{60, -24, -3, -36, 9};
constexpr EndRow kSnapAtStart{-360, 192, 36, 168, -24};
constexpr EndRow kSnapAtEnd{360, -168, -24, -192, 36};

std::string waypointName(std::size_t i) {
  return "reference.waypoints[" + std::to_string(i) + "]";
}

void validate(const std::vector<Waypoint>& w) {
  if (w.empty()) throw std::invalid_argument("reference.waypoints: expected at least one waypoint");
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i].t_s)) {
      throw std::invalid_argument(waypointName(i) + ".t_s must be finite");
    }
    if (i == 0 && !(w[i].t_s >= 0)) {
      throw std::invalid_argument(waypointName(i) + ".t_s must be >= 0");
    }
    if (i > 0 && !(w[i].t_s > w[i - 1].t_s)) {
      throw std::invalid_argument(waypointName(i) + ".t_s must be after the previous waypoint's");
    }
    if (!w[i].position_W_m.allFinite() || !std::isfinite(w[i].yaw_rad)) {
      throw std::invalid_argument(waypointName(i) + ": position and yaw must be finite");
    }
  }
}

/// The velocities and accelerations at the waypoints: zero at the first and the last, at the
/// interior ones those that make jerk and snap continuous (see the header).
void solveInteriorDerivatives(const std::vector<Waypoint>& w, std::vector<Eigen::Vector3d>& v,
                              std::vector<Eigen::Vector3d>& a) {
  const std::size_t n = w.size();
  v.assign(n, Eigen::Vector3d::Zero());
  a.assign(n, Eigen::Vector3d::Zero());
  if (n < 3) return;
  const Eigen::Index unknowns = 2 * static_cast<Eigen::Index>(n - 2);
  auto h = [&](std::size_t k) { return w[k + 1].t_s - w[k].t_s; };
  // Unknowns scaled by the local time scale s_j (V_j = v_j s_j, A_j = a_j s_j^2), the jerk and
  // snap rows at waypoint i multiplied by s_i^3 and s_i^4: each entry is then O(1) for segments
  // of comparable length, whatever the time unit.
  auto scale = [&](std::size_t j) { return 0.5 * (h(j - 1) + h(j)); };
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(unknowns) * 6);
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(unknowns, 3);
  auto term = [&](Eigen::Index row, std::size_t j, int order, double coefficient) {
    if (j == 0 || j == n - 1) return;  // an end waypoint: at rest, nothing unknown
    const Eigen::Index col = 2 * static_cast<Eigen::Index>(j - 1) + (order - 1);
    entries.emplace_back(row, col, coefficient / std::pow(scale(j), order));
  };
  // Adds sign * (the end derivative `r` of segment k, of time order d) * row_scale to `row`.
  auto add = [&](Eigen::Index row, std::size_t k, const EndRow& r, int d, double factor) {
    const double hk = h(k);
    rhs.row(row) -=
        factor * r.dp / std::pow(hk, d) * (w[k + 1].position_W_m - w[k].position_W_m).transpose();
    term(row, k, 1, factor * r.v0 / std::pow(hk, d - 1));
    term(row, k, 2, factor * r.a0 / std::pow(hk, d - 2));
    term(row, k + 1, 1, factor * r.v1 / std::pow(hk, d - 1));
    term(row, k + 1, 2, factor * r.a1 / std::pow(hk, d - 2));
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Index jerk_row = 2 * static_cast<Eigen::Index>(i - 1);
    const double s = scale(i);
    add(jerk_row, i - 1, kJerkAtEnd, 3, std::pow(s, 3));  // jerk just before waypoint i ...
    add(jerk_row, i, kJerkAtStart, 3, -std::pow(s, 3));   // ... minus just after it = 0
    add(jerk_row + 1, i - 1, kSnapAtEnd, 4, std::pow(s, 4));
    add(jerk_row + 1, i, kSnapAtStart, 4, -std::pow(s, 4));
  }
  Eigen::SparseMatrix<double> matrix(unknowns, unknowns);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(matrix);
  if (lu.info() != Eigen::Success) {
    throw std::invalid_argument("reference.waypoints: the spline's equations are singular");
  }
  const Eigen::MatrixX3d x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) {
    throw std::invalid_argument(
        "reference.waypoints: the spline's equations have no finite solution");
  }
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const Eigen::Index row = 2 * static_cast<Eigen::Index>(j - 1);
    v[j] = x.row(row).transpose() / scale(j);
    a[j] = x.row(row + 1).transpose() / std::pow(scale(j), 2);
  }
}

/// The rest-to-rest minimum-jerk profile 10 tau^3 - 15 tau^4 + 6 tau^5 (0 -> 1 over [0, 1]).
double restToRest(double tau) {
  return tau * tau * tau * (10.0 + tau * (-15.0 + tau * 6.0));
}

}  // namespace

WaypointReference::WaypointReference(std::vector<Waypoint> waypoints)
    : waypoints_(std::move(waypoints)) {
  validate(waypoints_);
  std::vector<Eigen::Vector3d> v, a;
  solveInteriorDerivatives(waypoints_, v, a);
  for (std::size_t k = 0; k + 1 < waypoints_.size(); ++k) {
    const double h = waypoints_[k + 1].t_s - waypoints_[k].t_s;
    const Eigen::Vector3d dp = waypoints_[k + 1].position_W_m - waypoints_[k].position_W_m;
    const Eigen::Vector3d v0 = v[k] * h, v1 = v[k + 1] * h;
    const Eigen::Vector3d a0 = a[k] * (h * h), a1 = a[k + 1] * (h * h);
    coefficients_.push_back({waypoints_[k].position_W_m, v0, 0.5 * a0,
                             10.0 * dp - 6.0 * v0 - 4.0 * v1 - 0.5 * (3.0 * a0 - a1),
                             -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 0.5 * (3.0 * a0 - 2.0 * a1),
                             6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * (a0 - a1)});
  }
}

Reference WaypointReference::at(double t_s) const {
  Reference r;
  if (!(t_s >= waypoints_.front().t_s)) {  // before the first (or NaN): hold the first
    r.p_W = waypoints_.front().position_W_m;
    r.yaw_rad = waypoints_.front().yaw_rad;
    return r;
  }
  const auto after = std::upper_bound(waypoints_.begin(), waypoints_.end(), t_s,
                                      [](double t, const Waypoint& w) { return t < w.t_s; });
  const std::size_t k = static_cast<std::size_t>(after - waypoints_.begin()) - 1;
  if (k + 1 >= waypoints_.size()) {  // at or after the last: hold the last
    r.p_W = waypoints_.back().position_W_m;
    r.yaw_rad = waypoints_.back().yaw_rad;
    return r;
  }
  const double h = waypoints_[k + 1].t_s - waypoints_[k].t_s;
  const double tau = (t_s - waypoints_[k].t_s) / h;
  const std::array<Eigen::Vector3d, 6>& c = coefficients_[k];
  r.p_W = c[0] + tau * (c[1] + tau * (c[2] + tau * (c[3] + tau * (c[4] + tau * c[5]))));
  r.v_W =
      (c[1] + tau * (2.0 * c[2] + tau * (3.0 * c[3] + tau * (4.0 * c[4] + tau * 5.0 * c[5])))) / h;
  r.a_W = (2.0 * c[2] + tau * (6.0 * c[3] + tau * (12.0 * c[4] + tau * 20.0 * c[5]))) / (h * h);
  r.yaw_rad =
      waypoints_[k].yaw_rad + (waypoints_[k + 1].yaw_rad - waypoints_[k].yaw_rad) * restToRest(tau);
  return r;
}

}  // namespace slungsim
