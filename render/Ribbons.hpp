#pragma once
// Screen-facing ribbons for polylines (trail, reference path): each segment becomes two
// triangles a constant number of pixels wide, 1 px wider than asked with an across-the-ribbon
// coordinate (-1..1) so the fragment shader antialiases the edges analytically.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "render/Camera.hpp"

namespace slungsim {

/// Floats per ribbon vertex: position (3), rgba (4), across (1).
inline constexpr int kRibbonFloats = 8;

/// Appends the triangles of the polyline `pts` to `out`; alpha goes linearly from `alpha_old`
/// (first point) to `alpha_new` (last). Non-finite and repeated points are skipped.
void appendRibbon(std::vector<float>& out, std::span<const Eigen::Vector3d> pts, const Camera& cam,
                  double width_px, const Eigen::Vector3f& rgb, float alpha_old, float alpha_new);

}  // namespace slungsim
