#include "render/GroundPass.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "render/GlHeaders.hpp"
#include "render/PayloadShape.hpp"
#include "render/SceneColors.hpp"
#include "render/ShaderSources.hpp"  // generated from render/shaders/

namespace slungsim {

namespace {
/// plane.frag with these parts compiled in.
std::string variant(std::initializer_list<const char*> defines) {
  std::string src = shaders::plane_frag;
  for (const char* d : defines) src = ShaderProgram::withDefine(src.c_str(), d);
  return src;
}
}  // namespace

GroundPass::GroundPass(const SceneInfo& scene, double mass_radius_m, int width_px, int height_px,
                       bool full_shader)
    : scene_(scene),
      mass_radius_m_(mass_radius_m),
      width_px_(width_px),
      height_px_(height_px),
      full_shader_(full_shader),
      bare_("ground", shaders::plane_vert, shaders::plane_frag),
      fog_("ground+fog", shaders::plane_vert, variant({"GROUND_FOG"}).c_str()),
      shadows_("ground+shadows", shaders::plane_vert, variant({"GROUND_SHADOWS"}).c_str()),
      shadows_fog_("ground+shadows+fog", shaders::plane_vert,
                   variant({"GROUND_SHADOWS", "GROUND_FOG"}).c_str()),
      full_("ground+shadows+fog+rings", shaders::plane_vert,
            variant({"GROUND_SHADOWS", "GROUND_FOG", "GROUND_RINGS"}).c_str()) {}

void GroundPass::drawPlane(ShaderProgram& prog, const Plane& p, const Camera& cam,
                           const Eigen::Matrix4f& vp) {
  prog.use();
  prog.set("u_vp", vp);
  prog.set("u_eye", Eigen::Vector3f(cam.eye_W().cast<float>()));
  prog.set("u_fog", Eigen::Vector3f(0.80f, 0.86f, 0.93f));
  prog.set("u_fog_range", Eigen::Vector2f(40.0f, 220.0f));
  prog.set("u_color_u", scene_colors::kAxisX);
  prog.set("u_color_v", scene_colors::kAxisY);
  prog.set("u_ring_color", scene_colors::kContact);
  prog.set("u_origin", Eigen::Vector3f(p.origin.cast<float>()));
  prog.set("u_half_u", Eigen::Vector3f((p.half * p.u).cast<float>()));
  prog.set("u_half_v", Eigen::Vector3f((p.half * p.v).cast<float>()));
  prog.set("u_axis_u", Eigen::Vector3f(p.u.cast<float>()));
  prog.set("u_axis_v", Eigen::Vector3f(p.v.cast<float>()));
  prog.set("u_base", p.base);
  prog.set("u_blob_on", p.blobs ? 1.0f : 0.0f);
  glUniform4fv(prog.uniform("u_blobs"), 2, p.blob_data[0].data());
  glUniform4fv(prog.uniform("u_rings"), 2, p.rings[0].data());  // -1 (a no-op) without rings
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

/// Window rectangle {x, y, w, h} (GL, bottom-up) outside which no shadow blob changes a pixel:
/// the screen box of the 32-gons on the ground circumscribing each blob's disc of radius
/// blobReach (the polygons contain the discs, so their projections contain the discs'), + 2 px
/// for the interpolation of the ground point; the whole viewport if a vertex may be behind the
/// camera; empty if both blobs are off.
std::array<int, 4> GroundPass::blobRect(const Camera& cam,
                                        const std::array<Eigen::Vector4f, 2>& blobs,
                                        double ground_z_m) const {
  constexpr int kSides = 32;
  const Eigen::Matrix4d vp = cam.viewProjection();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  bool any = false;
  for (const Eigen::Vector4f& b : blobs) {
    if (!(b.w() > 0.0f)) continue;  // strength 0: 1 - 0 exp(..) = 1 exactly
    const double vertex_m =
        blobReach(b.w()) * std::max(static_cast<double>(b.z()), 1e-3) / std::cos(M_PI / kSides);
    for (int i = 0; i < kSides; ++i) {
      const double a = 2.0 * M_PI * i / kSides;
      const Eigen::Vector4d clip =
          vp * Eigen::Vector4d(b.x() + vertex_m * std::cos(a), b.y() + vertex_m * std::sin(a),
                               ground_z_m, 1.0);
      if (!(clip.w() > 1e-6) || !clip.allFinite()) return {0, 0, width_px_, height_px_};
      const double px = (0.5 * clip.x() / clip.w() + 0.5) * width_px_;
      const double py = (0.5 * clip.y() / clip.w() + 0.5) * height_px_;
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
      any = true;
    }
  }
  if (!any) return {0, 0, 0, 0};
  const int ix0 = std::clamp(static_cast<int>(std::floor(x0)) - 2, 0, width_px_);
  const int ix1 = std::clamp(static_cast<int>(std::ceil(x1)) + 2, 0, width_px_);
  const int iy0 = std::clamp(static_cast<int>(std::floor(y0)) - 2, 0, height_px_);
  const int iy1 = std::clamp(static_cast<int>(std::ceil(y1)) + 2, 0, height_px_);
  return {ix0, iy0, std::max(ix1 - ix0, 0), std::max(iy1 - iy0, 0)};
}

/// The distance from a blob of strength w, in blob radii, beyond which plane.frag's
/// 1 - w exp(-2.5 d^2) rounds to 1.0 in float: w exp(-2.5 d^2) < 2^-25 (half the spacing of the
/// floats below 1), with a factor e^-1 to spare for the shader's approximate exp. 2.66 radii
/// for the strongest blob (w = 0.55).
double GroundPass::blobReach(double w) {
  return std::sqrt(std::max(std::log(w) + 25.0 * std::log(2.0) + 1.0, 0.0) / 2.5);
}

/// The window rows [first, last) (GL, bottom-up) that may see ground fogged, i.e. farther than
/// kFogStart_m from the eye (plane.frag: nearer, smoothstep is 0 and mix leaves col exactly as
/// it is). A row sees the plane inside the quadrilateral its four corner rays cut out of it, and
/// the distance from the eye is largest at a vertex of it (convex), so a row is fog-free if its
/// four corner rays hit the plane in front of the eye within kFogStart_m - 1 m (1 m for the
/// interpolation of the ground point; a ray that misses the plane counts as far).
std::array<int, 2> GroundPass::fogRows(const Camera& cam, double ground_z_m) const {
  const Eigen::Matrix4d inv_vp = cam.viewProjection().inverse();
  const Eigen::Vector3d eye = cam.eye_W();
  auto onPlane = [&](double wx, double wy) {  // the ray through window point (wx, wy) and z = g
    const Eigen::Vector2d ndc(2.0 * wx / width_px_ - 1.0, 2.0 * wy / height_px_ - 1.0);
    const Eigen::Vector4d n = inv_vp * Eigen::Vector4d(ndc.x(), ndc.y(), -1.0, 1.0);
    const Eigen::Vector4d f = inv_vp * Eigen::Vector4d(ndc.x(), ndc.y(), 1.0, 1.0);
    const Eigen::Vector3d a = n.head<3>() / n.w(), b = f.head<3>() / f.w();
    const double t = (ground_z_m - a.z()) / (b.z() - a.z());
    return std::isfinite(t) && t >= 0.0 && std::isfinite(n.w() * f.w()) &&
           (a + t * (b - a) - eye).norm() < kFogStart_m - 1.0;
  };
  std::vector<char> near_edge(height_px_ + 1);  // both ends of row boundary y near
  for (int y = 0; y <= height_px_; ++y) near_edge[y] = onPlane(0, y) && onPlane(width_px_, y);
  int first = height_px_, last = 0;
  for (int y = 0; y < height_px_; ++y) {
    if (near_edge[y] && near_edge[y + 1]) continue;
    first = std::min(first, y);
    last = y + 1;
  }
  return {std::max(first - 2, 0), last > 0 ? std::min(last + 2, height_px_) : 0};
}

/// The ground in scissored cells of one draw each: the rows split where the blobs' rectangle and
/// the fogged rows begin and end, the blobs' rows split where the rectangle's columns do; each
/// cell by the program with only what can change its pixels (blobs inside the rectangle, fog in
/// the fogged rows). The same triangle each time, and every pixel in one cell: each pixel is
/// computed as one draw with the full program would.
void GroundPass::drawSplitGround(const Plane& p, const std::array<int, 4>& blob_rect,
                                 const std::array<int, 2>& fog_rows, const Camera& cam,
                                 const Eigen::Matrix4f& vp) {
  const int W = width_px_, H = height_px_;
  const auto [bx, by, bw, bh] = blob_rect;  // GL window coordinates, bottom-up
  const bool blobs = bw > 0 && bh > 0;
  std::vector<int> cuts = {0, H, fog_rows[0], fog_rows[1]};
  if (blobs) cuts.insert(cuts.end(), {by, by + bh});
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  glEnable(GL_SCISSOR_TEST);
  auto cell = [&](int x0, int x1, int y0, int y1, bool shadows, bool fog) {
    if (x1 <= x0 || y1 <= y0) return;
    glScissor(x0, y0, x1 - x0, y1 - y0);
    drawPlane(shadows ? (fog ? shadows_fog_ : shadows_) : (fog ? fog_ : bare_), p, cam, vp);
  };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const int y0 = std::max(cuts[i], 0), y1 = std::min(cuts[i + 1], H);
    const bool fog = y0 >= fog_rows[0] && y1 <= fog_rows[1];
    if (blobs && y0 >= by && y1 <= by + bh) {
      cell(0, bx, y0, y1, false, fog);
      cell(bx, bx + bw, y0, y1, true, fog);
      cell(bx + bw, W, y0, y1, false, fog);
    } else {
      cell(0, W, y0, y1, false, fog);
    }
  }
  glDisable(GL_SCISSOR_TEST);
}

/// Soft shadows of the vehicle and the mass: {x, y, radius, strength}.
std::array<Eigen::Vector4f, 2> GroundPass::shadowBlobs(const SimSample& s) const {
  const double d = scene_.arm_length_m, g = scene_.groundZ_m();
  const Eigen::Vector3d& pv = s.body.vehicles.front().p_W;
  const Eigen::Vector3d& pm = s.body.p_mass_W;
  const double zv = std::max(pv.z() - g, 0.0), zm = std::max(pm.z() - g, 0.0);
  return {
      Eigen::Vector4d(pv.x(), pv.y(), 1.3 * d + 0.25 * zv, 0.55 * std::exp(-zv / 6.0))
          .cast<float>(),
      Eigen::Vector4d(pm.x(), pm.y(), 2.0 * mass_radius_m_ + 0.25 * zm, 0.45 * std::exp(-zm / 6.0))
          .cast<float>()};
}

/// Rings on the ground around the vehicle and the load while they touch it: {x, y, r, on}.
std::array<Eigen::Vector4f, 2> GroundPass::contactRings(const SimSample& s) const {
  const GroundTouch touch = groundTouch(s, scene_);
  const Eigen::Vector3d& pv = s.body.vehicles.front().p_W;
  const Eigen::Vector3d& pm = s.body.p_mass_W;
  return {
      Eigen::Vector4d(pv.x(), pv.y(), 1.6 * scene_.arm_length_m, touch.vehicle ? 1.0 : 0.0)
          .cast<float>(),
      Eigen::Vector4d(pm.x(), pm.y(), std::max(3.0 * mass_radius_m_, 0.12), touch.load ? 1.0 : 0.0)
          .cast<float>()};
}

/// Ground (and the x–z backdrop of the side views). The full shader while a ring is on (or
/// `ground_full_shader`); otherwise the blobs only inside their rectangle (blobRect).
long GroundPass::draw(const SceneFrame& f, const Camera& cam, const Eigen::Matrix4f& vp) {
  glBindVertexArray(vao_.get());  // the vertex shader makes the quad from gl_VertexID
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const SimSample& s = f.sample;
  const std::array<Eigen::Vector4f, 2> rings = contactRings(s);
  const bool ring = rings[0].w() > 0.0f || rings[1].w() > 0.0f || full_shader_;
  const double g = scene_.groundZ_m();
  const bool above = s.body.vehicles.front().p_W.z() > g - 0.01;
  const Plane ground{Eigen::Vector3d(std::round(cam.eye_W().x()), std::round(cam.eye_W().y()), g),
                     Eigen::Vector3d::UnitX(),
                     Eigen::Vector3d::UnitY(),
                     400.0,
                     Eigen::Vector3f(0.60f, 0.64f, 0.56f),
                     above,
                     shadowBlobs(s),
                     rings};
  if (ring) {
    drawPlane(full_, ground, cam, vp);
  } else {  // !above: u_blob_on = 0, shade = 1 - 0 exp(..) = 1 exactly: no blob rectangle
    const std::array<int, 4> none = {0, 0, 0, 0};
    drawSplitGround(ground, above ? blobRect(cam, ground.blob_data, g) : none, fogRows(cam, g), cam,
                    vp);
  }
  long triangles = 2;
  if (f.xz_backdrop) {
    const Plane back{Eigen::Vector3d(std::round(s.body.vehicles.front().p_W.x()),
                                     s.body.vehicles.front().p_W.y() + 8.0, 0.0),
                     Eigen::Vector3d::UnitX(),
                     Eigen::Vector3d::UnitZ(),
                     300.0,
                     Eigen::Vector3f(0.86f, 0.89f, 0.93f),
                     false,
                     ground.blob_data,
                     {Eigen::Vector4f::Zero(), Eigen::Vector4f::Zero()}};
    drawPlane(full_shader_ ? full_ : fog_, back, cam, vp);
    triangles += 2;
  }
  return triangles;
}

}  // namespace slungsim
