#include "render/Ribbons.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace slungsim {

void appendRibbon(std::vector<float>& out, std::span<const Eigen::Vector3d> pts, const Camera& cam,
                  double width_px, const Eigen::Vector3f& rgb, float alpha_old, float alpha_new) {
  if (pts.size() < 2) return;
  const std::size_t n = pts.size();
  auto side = [&](std::size_t i) {
    const Eigen::Vector3d t = (pts[std::min(i + 1, n - 1)] - pts[i == 0 ? 0 : i - 1]).normalized();
    const Eigen::Vector3d view =
        cam.isOrthographic() ? cam.forward_W() : Eigen::Vector3d(pts[i] - cam.eye_W());
    Eigen::Vector3d sd = t.cross(view);
    if (sd.norm() < 1e-9) sd = t.unitOrthogonal();
    // 1 px wider than asked: the outermost half pixel on each side is the AA fringe.
    return Eigen::Vector3d(sd.normalized() * (0.5 * (width_px + 1.0) * cam.metresPerPixel(pts[i])));
  };
  auto vtx = [&](const Eigen::Vector3d& p, float a, float across) {
    out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                           static_cast<float>(p.z()), rgb.x(), rgb.y(), rgb.z(), a, across});
  };
  Eigen::Vector3d s0 = side(0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (!(pts[i + 1] - pts[i]).allFinite() || (pts[i + 1] - pts[i]).norm() < 1e-9) continue;
    const Eigen::Vector3d s1 = side(i + 1);
    const float a0 = alpha_old + (alpha_new - alpha_old) * static_cast<float>(i) / (n - 1);
    const float a1 = alpha_old + (alpha_new - alpha_old) * static_cast<float>(i + 1) / (n - 1);
    vtx(pts[i] - s0, a0, -1.0f);
    vtx(pts[i] + s0, a0, 1.0f);
    vtx(pts[i + 1] + s1, a1, 1.0f);
    vtx(pts[i] - s0, a0, -1.0f);
    vtx(pts[i + 1] + s1, a1, 1.0f);
    vtx(pts[i + 1] - s1, a1, -1.0f);
    s0 = s1;
  }
}

}  // namespace slungsim
