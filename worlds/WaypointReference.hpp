#pragma once
// Timed waypoints joined by the minimum-jerk spline (reference.kind: waypoints).
//
// The path through waypoints p_0 .. p_{N-1} at times t_0 < .. < t_{N-1} is the one of least
// integrated squared jerk, int |p'''|^2 dt over [t_0, t_{N-1}], that passes through every p_i at
// t_i and starts and ends at rest (v = a = 0 at t_0 and t_{N-1}). Its Euler-Lagrange equation,
// p^(6) = 0, makes every segment a quintic; varying the free velocity and acceleration at an
// interior waypoint makes the jump of snap and of jerk there vanish, so the spline is C4 at the
// interior waypoints (C2 is what the laws need: p_W, v_W and a_W are continuous). Each segment is
// written as the quintic Hermite polynomial of its end values (p, v, a); the interior v_i and a_i
// solve the 2 (N - 2) linear equations "jerk and snap continuous" (one sparse LU for the three
// axes; the unknowns and equations are scaled by the local segment length so the system is
// O(1) whatever the time unit). One segment at rest at both ends is the closed form
// p_0 + (p_1 - p_0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = (t - t_0) / (t_1 - t_0).
//
// Before t_0 the reference holds p_0, after t_{N-1} it holds p_{N-1} (v = a = 0 in both). At each
// waypoint time the position is that waypoint's exactly (the segment starting there is evaluated
// at tau = 0). Yaw goes from one waypoint's to the next along the same one-segment rest-to-rest
// profile, as the numbers are given (3 -> -3 rad turns through 0, not across pi). The spline has
// no abrupt change: abruptChangeTimes_s is empty.

#include <array>
#include <vector>

#include "controllers/Controller.hpp"

namespace slungsim {

struct Waypoint {
  double t_s = 0.0;
  Eigen::Vector3d position_W_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

class WaypointReference final : public ReferenceTrajectory {
 public:
  /// Throws std::invalid_argument naming the waypoint for: no waypoint, a non-finite or negative
  /// first time, times not strictly increasing, a non-finite position or yaw.
  explicit WaypointReference(std::vector<Waypoint> waypoints);
  Reference at(double t_s) const override;

 private:
  std::vector<Waypoint> waypoints_;
  /// Per segment k (waypoint k to k + 1): the coefficients c_0 .. c_5 of the quintic in
  /// tau = (t - t_k) / h_k, positions in metres.
  std::vector<std::array<Eigen::Vector3d, 6>> coefficients_;
};

}  // namespace slungsim
