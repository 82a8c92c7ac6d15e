#pragma once
// The payload's drawn shape as geometry, independent of GL: the polyline from the attachment
// through every joint to the load (rod: one segment; chain: one per link; cable: one when taut,
// a sagging curve when slack), and whether the vehicle and the load touch the ground. The scene
// parts (cylinders along the polyline, contact rings on the ground) and the HUD read these.

#include <Eigen/Core>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

/// A cable is drawn slack when attachment-to-load is shorter than its length by more than this.
inline constexpr double kCableSlackTolerance_m = 1e-3;
/// Segments of a slack cable's drawn curve.
inline constexpr int kSlackCableSegments = 12;
/// A body is drawn touching the ground within its contact radius plus this.
inline constexpr double kGroundContactTolerance_m = 1e-3;

/// Kind cable and attachment-to-load shorter than scene.cable_length_m - kCableSlackTolerance_m.
bool cableSlack(const SimSample& sample, const SceneInfo& scene);

/// The drawn points, attachment first, load last: rod {hinge, mass}; chain {hinge, the lower
/// end of every link but the last, the load}; cable {hinge, load} when taut, else
/// slackCableCurve(hinge, load, cable length).
std::vector<Eigen::Vector3d> payloadPolyline(const SimSample& sample, const SceneInfo& scene);

/// A slack line of length `length_m` hanging between `top_W` and `end_W`: `segments` + 1 points
/// of the parabola p(s) = top + s (end - top) + 4 s (1 - s) d n, s = k / segments, in the
/// vertical plane through the two ends, n the unit vector in that plane perpendicular to the
/// chord and pointing down (a horizontal one, world x if possible, when the chord is vertical).
/// The sag d >= 0 is solved (bisection, to machine precision) so that the polyline itself, the
/// curve as drawn, is `length_m` long; a parabola rather than a catenary: the same look at these
/// sags, monotonic in d and solvable for any chord (a catenary has no solution for a vertical
/// one). A chord at least `length_m` long gives the straight segment (d = 0).
std::vector<Eigen::Vector3d> slackCableCurve(const Eigen::Vector3d& top_W,
                                             const Eigen::Vector3d& end_W, double length_m,
                                             int segments = kSlackCableSegments);

/// Length of a polyline [m].
double polylineLength_m(const std::vector<Eigen::Vector3d>& points);

/// Which bodies touch the ground (ground enabled, and the body's lowest point within
/// kGroundContactTolerance_m of the plane or below it).
struct GroundTouch {
  bool vehicle = false;
  bool load = false;
};
GroundTouch groundTouch(const SimSample& sample, const SceneInfo& scene);

}  // namespace slungsim
