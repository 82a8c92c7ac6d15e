#include "render/PayloadShape.hpp"

#include <algorithm>
#include <cmath>

namespace slungsim {

namespace {

/// The curve of slackCableCurve for a given sag d, into `out` (resized to segments + 1).
void parabola(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n,
              double d, int segments, std::vector<Eigen::Vector3d>& out) {
  out.resize(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k) {
    const double s = static_cast<double>(k) / segments;
    out[k] = a + s * (b - a) + 4.0 * s * (1.0 - s) * d * n;
  }
  out.back() = b;  // exactly the load, whatever the rounding of a + 1 (b - a)
}

/// The sag direction: world down with its component along the chord removed, or, for a
/// (near-)vertical chord, world x (else y) likewise.
Eigen::Vector3d sagDirection(const Eigen::Vector3d& chord) {
  const double len = chord.norm();
  const Eigen::Vector3d c = len > 1e-12 ? Eigen::Vector3d(chord / len) : Eigen::Vector3d::UnitX();
  for (const Eigen::Vector3d& w :
       {Eigen::Vector3d(-Eigen::Vector3d::UnitZ()), Eigen::Vector3d(Eigen::Vector3d::UnitX()),
        Eigen::Vector3d(Eigen::Vector3d::UnitY())}) {
    const Eigen::Vector3d n = w - w.dot(c) * c;
    if (n.norm() > 1e-3) return n.normalized();
  }
  return -Eigen::Vector3d::UnitZ();  // unreachable: x and y cannot both be along c
}

}  // namespace

double polylineLength_m(const std::vector<Eigen::Vector3d>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  return total;
}

std::vector<Eigen::Vector3d> slackCableCurve(const Eigen::Vector3d& top_W,
                                             const Eigen::Vector3d& end_W, double length_m,
                                             int segments) {
  segments = std::max(segments, 2);
  const Eigen::Vector3d chord = end_W - top_W;
  if (!(chord.norm() < length_m) || !chord.allFinite()) return {top_W, end_W};
  const Eigen::Vector3d n = sagDirection(chord);
  // n is perpendicular to the chord, so segment k is sqrt(|c|^2 ds^2 + (db_k d)^2) long, db_k the
  // step of the bump 4 s (1 - s): the length grows strictly with d (db_k = 0 only for the middle
  // segment of an odd count) and is at least d sum |db_k| = 2 d max b_k >= d, so the root lies
  // in [0, L].
  std::vector<Eigen::Vector3d> pts;
  double lo = 0.0, hi = length_m;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * length_m; ++it) {
    const double mid = 0.5 * (lo + hi);
    parabola(top_W, end_W, n, mid, segments, pts);
    (polylineLength_m(pts) < length_m ? lo : hi) = mid;
  }
  parabola(top_W, end_W, n, 0.5 * (lo + hi), segments, pts);
  return pts;
}

bool cableSlack(const SimSample& s, const SceneInfo& scene) {
  if (scene.payload_kind != PayloadKind::Cable) return false;
  const double distance = (s.body.p_mass_W - s.body.vehicles.front().p_attachment_W).norm();
  return distance < scene.cable_length_m - kCableSlackTolerance_m;
}

std::vector<Eigen::Vector3d> payloadPolyline(const SimSample& s, const SceneInfo& scene) {
  const Eigen::Vector3d& hinge = s.body.vehicles.front().p_attachment_W;
  const Eigen::Vector3d& load = s.body.p_mass_W;
  if (scene.payload_kind == PayloadKind::Chain) {
    std::vector<Eigen::Vector3d> pts{hinge};
    for (std::size_t i = 0; i + 1 < s.body.links.size(); ++i)
      pts.push_back(s.body.links[i].p_end_W);
    pts.push_back(load);
    return pts;
  }
  if (cableSlack(s, scene)) return slackCableCurve(hinge, load, scene.cable_length_m);
  return {hinge, load};
}

GroundTouch groundTouch(const SimSample& s, const SceneInfo& scene) {
  GroundTouch t;
  if (!scene.ground_enabled) return t;
  const double h = scene.ground_height_m + kGroundContactTolerance_m;
  t.vehicle = s.body.vehicles.front().p_W.z() - scene.vehicle_contact_radius_m <= h;
  t.load = s.body.p_mass_W.z() - scene.load_contact_radius_m <= h;
  return t;
}

}  // namespace slungsim
