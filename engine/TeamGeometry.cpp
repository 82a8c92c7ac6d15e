#include "engine/TeamGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slungsim {

// The closest points p0 + s d1, q0 + t d2 with s, t in [0, 1]: the unconstrained minimum of the
// squared distance, clamped to the square edge by edge (each clamp of one parameter followed by
// the other's exact minimiser on that edge).
double segmentDistance_m(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kPoint = 1e-24;  // squared length of a degenerate segment [m^2]
  double s = 0.0, t = 0.0;
  if (a <= kPoint && e <= kPoint) return r.norm();
  if (a <= kPoint) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kPoint) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).norm();
}

std::string TeamContact::describe() const {
  switch (kind) {
    case TeamContactKind::VehicleVehicle:
      return "vehicles " + std::to_string(a) + " and " + std::to_string(b) + " touched";
    case TeamContactKind::LineLine:
      return "lines " + std::to_string(a) + " and " + std::to_string(b) + " touched";
    case TeamContactKind::VehicleLine:
      return "vehicle " + std::to_string(a) + " touched line " + std::to_string(b);
  }
  return "";
}

TeamClearance teamClearance(const TeamKinematics& k, const TeamBodyParams& params,
                            double line_radius_m) {
  TeamClearance c;
  c.min_vehicle_gap_m = std::numeric_limits<double>::infinity();
  auto touch = [&](TeamContactKind kind, std::size_t a, std::size_t b, double gap) {
    if (gap <= 0 && !c.contact) c.contact = TeamContact{kind, a, b, gap};
  };
  const std::size_t n = k.vehicles.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double gap = (k.vehicles[i].p_W - k.vehicles[j].p_W).norm() -
                         params.vehicles[i].collision_radius_m -
                         params.vehicles[j].collision_radius_m;
      c.min_vehicle_gap_m = std::min(c.min_vehicle_gap_m, gap);
      touch(TeamContactKind::VehicleVehicle, i, j, gap);
    }
  }
  // a vehicle on a line before the lines: its own line's top touches that line too
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t l = 0; l < k.lines.size(); ++l) {
      if (params.lines[l].vehicle == v) continue;  // its own line hangs from it
      const TeamKinematics::Line& line = k.lines[l];
      const double gap =
          segmentDistance_m(k.vehicles[v].p_W, k.vehicles[v].p_W, line.p_top_W, line.p_bottom_W) -
          params.vehicles[v].collision_radius_m - line_radius_m;
      touch(TeamContactKind::VehicleLine, v, l, gap);
    }
  }
  for (std::size_t i = 0; i < k.lines.size(); ++i) {
    for (std::size_t j = i + 1; j < k.lines.size(); ++j) {
      const TeamKinematics::Line &li = k.lines[i], &lj = k.lines[j];
      const bool shared =
          (params.lines[i].point_P_m - params.lines[j].point_P_m).norm() < 2 * line_radius_m;
      const Eigen::Vector3d bottom_i = shared ? 0.5 * (li.p_top_W + li.p_bottom_W) : li.p_bottom_W;
      const Eigen::Vector3d bottom_j = shared ? 0.5 * (lj.p_top_W + lj.p_bottom_W) : lj.p_bottom_W;
      touch(TeamContactKind::LineLine, i, j,
            segmentDistance_m(li.p_top_W, bottom_i, lj.p_top_W, bottom_j) - 2 * line_radius_m);
    }
  }
  return c;
}

}  // namespace slungsim
