#include "render/SceneRenderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/GlHandle.hpp"
#include "render/GroundPass.hpp"
#include "render/InstancedMesh.hpp"
#include "render/PayloadShape.hpp"
#include "render/Ribbons.hpp"
#include "render/SceneColors.hpp"
#include "render/SceneParts.hpp"
#include "render/ShaderProgram.hpp"
#include "render/ShaderSources.hpp"  // generated from render/shaders/

namespace slungsim {

namespace {

void checkComplete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string("SceneRenderer: ") + what +
                             " framebuffer incomplete (status 0x" + std::to_string(status) + ")");
  }
}

}  // namespace

struct SceneRenderer::Impl {
  Options opt;
  SceneInfo scene;
  double mass_radius_m;
  std::vector<Eigen::Vector3d> reference_W;  // decimated

  ShaderProgram sky{"sky", shaders::sky_vert, shaders::sky_frag};
  GroundPass ground;
  ShaderProgram mesh{"mesh", shaders::mesh_vert, shaders::mesh_frag};
  ShaderProgram ribbon{"ribbon", shaders::ribbon_vert, shaders::ribbon_frag};
  ShaderProgram fxaa{"fxaa", shaders::fullscreen_vert, shaders::fxaa_frag};
  InstancedMesh box{MeshData::box()};
  InstancedMesh cylinder{MeshData::cylinder(14)};
  InstancedMesh sphere{MeshData::sphere(16, 10)};
  InstancedMesh cone{MeshData::cone(14)};
  GlVertexArray empty_vao = makeVertexArray();
  GlVertexArray ribbon_vao = makeVertexArray();
  GlBuffer ribbon_vbo = makeBuffer();
  std::size_t ribbon_capacity = 0;

  // Off-screen targets: FXAA copy texture, or multisampled renderbuffers (MSAA).
  GlFramebuffer fbo;
  GlTexture color_tex;
  GlRenderbuffer color_rb, depth_rb;

  SceneParts parts;
  std::vector<float> ribbon_data;
  long triangles = 0;

  Impl(const Options& o, const SceneInfo& s)
      : opt(o),
        scene(s),
        mass_radius_m(s.mass_radius_m > 0.0 ? s.mass_radius_m : 0.03),
        ground(s, mass_radius_m, o.width_px, o.height_px, o.ground_full_shader) {
    const std::size_t n = s.reference_path_W.size(), max_points = 600;
    const std::size_t stride = n > max_points ? (n + max_points - 1) / max_points : 1;
    for (std::size_t i = 0; i < n; i += stride) reference_W.push_back(s.reference_path_W[i]);
    if (n > 0 && (n - 1) % stride != 0) reference_W.push_back(s.reference_path_W.back());

    glBindVertexArray(ribbon_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, ribbon_vbo.get());
    const GLsizei stride_bytes = kRibbonFloats * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride_bytes, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride_bytes,
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride_bytes,
                          reinterpret_cast<void*>(7 * sizeof(float)));
    glBindVertexArray(0);
    if (opt.antialias == Antialias::Fxaa) createFxaaTarget();
    if (opt.antialias == Antialias::Msaa) createMsaaTarget();
    glBindFramebuffer(GL_FRAMEBUFFER, opt.target_framebuffer);
  }

  /// The scene goes straight into the target framebuffer; the region around the meshes is
  /// copied into this texture and filtered back (see resolveFxaa).
  void createFxaaTarget() {
    color_tex = makeTexture();
    glBindTexture(GL_TEXTURE_2D, color_tex.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, opt.width_px, opt.height_px, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    fbo = makeFramebuffer();  // only to blit into color_tex
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_tex.get(), 0);
    checkComplete("FXAA copy");
  }

  void createMsaaTarget() {
    fbo = makeFramebuffer();
    depth_rb = makeRenderbuffer();
    color_rb = makeRenderbuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int samples = std::clamp(opt.msaa_samples, 2, std::max(2, max_samples));
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, opt.width_px,
                                     opt.height_px);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              color_rb.get());
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, opt.width_px,
                                     opt.height_px);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb.get());
    checkComplete("off-screen MSAA");
  }

  /// Window rectangle {x, y, w, h} (GL, bottom-up) that contains every vehicle/payload mesh of
  /// this frame, grown by `pad_px` and clipped to the viewport; the whole viewport if a mesh may
  /// be behind the camera. Empty (w = 0) without meshes.
  std::array<int, 4> meshRect(const Camera& cam, int pad_px) const {
    const Eigen::Matrix4d vp = cam.viewProjection();
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    bool any = false, behind = false;
    parts.forEachFiltered([&](const MeshInstance& m, double z_lo) {
      const Eigen::Matrix4d mvp = vp * m.model_W.cast<double>();
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector4d clip =
            mvp * Eigen::Vector4d((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5,
                                  (i & 4) ? z_lo + 1.0 : z_lo, 1.0);
        if (!(clip.w() > 1e-6) || !clip.allFinite()) behind = true;
        const double px = (0.5 * clip.x() / clip.w() + 0.5) * opt.width_px;
        const double py = (0.5 * clip.y() / clip.w() + 0.5) * opt.height_px;
        x0 = std::min(x0, px);
        x1 = std::max(x1, px);
        y0 = std::min(y0, py);
        y1 = std::max(y1, py);
        any = true;
      }
    });
    if (behind) return {0, 0, opt.width_px, opt.height_px};
    if (!any) return {0, 0, 0, 0};
    auto clampX = [&](double v) {
      return static_cast<int>(std::clamp(v, 0.0, 1.0 * opt.width_px));
    };
    auto clampY = [&](double v) {
      return static_cast<int>(std::clamp(v, 0.0, 1.0 * opt.height_px));
    };
    const int ix0 = clampX(std::floor(x0) - pad_px), ix1 = clampX(std::ceil(x1) + pad_px);
    const int iy0 = clampY(std::floor(y0) - pad_px), iy1 = clampY(std::ceil(y1) + pad_px);
    return {ix0, iy0, std::max(ix1 - ix0, 0), std::max(iy1 - iy0, 0)};
  }

  /// FXAA where it is needed: the ground, backdrop and sky are antialiased in their shaders and
  /// the ribbons analytically, so only the meshes have hard edges. Their rectangle (plus the
  /// filter's reach) is copied from the framebuffer into color_tex and filtered back in place.
  void resolveFxaa(const Camera& cam) {
    const std::array<int, 4> out = meshRect(cam, 2);
    if (out[2] == 0 || out[3] == 0) return;
    const std::array<int, 4> in = meshRect(cam, 2 + 8);  // taps reach <= 5 px
    // A same-format blit is a plain copy in llvmpipe (glCopyTexSubImage2D took twice as long).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, opt.target_framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo.get());
    glBlitFramebuffer(in[0], in[1], in[0] + in[2], in[1] + in[3], in[0], in[1], in[0] + in[2],
                      in[1] + in[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, opt.target_framebuffer);
    glBindTexture(GL_TEXTURE_2D, color_tex.get());
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(out[0], out[1], out[2], out[3]);
    fxaa.use();
    glActiveTexture(GL_TEXTURE0);
    fxaa.set("u_tex", 0);
    fxaa.set("u_rcp", Eigen::Vector2f(1.0f / opt.width_px, 1.0f / opt.height_px));
    glBindVertexArray(empty_vao.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    triangles += 1;
  }

  /// Sky: one full-screen triangle at the far plane, only where nothing was drawn (early z).
  void drawSky(const Eigen::Matrix4f& inv_vp, const Eigen::Vector3f& sun) {
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glBindVertexArray(empty_vao.get());
    sky.use();
    sky.set("u_inv_vp", inv_vp);
    sky.set("u_sun", sun);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    triangles += 1;
  }

  void drawRibbons(const SceneFrame& f, const Camera& cam, const Eigen::Matrix4f& vp) {
    ribbon_data.clear();
    appendRibbon(ribbon_data, reference_W, cam, 2.5, scene_colors::kReference, 0.75f, 0.75f);
    appendRibbon(ribbon_data, f.trail_W, cam, 3.5, scene_colors::kTrail, 0.15f, 0.95f);
    const DropLine drop = dropLine(f.sample, scene, cam);
    if (drop.visible) {
      const std::array<Eigen::Vector3d, 2> line = {drop.top_W, drop.foot_W};
      appendRibbon(ribbon_data, line, cam, 2.0, scene_colors::kDropLine, 0.85f, 0.85f);
    }
    if (ribbon_data.empty()) return;
    ribbon.use();
    ribbon.set("u_vp", vp);
    glBindVertexArray(ribbon_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, ribbon_vbo.get());
    const std::size_t bytes = ribbon_data.size() * sizeof(float);
    if (bytes > ribbon_capacity) {
      ribbon_capacity = 2 * bytes;
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ribbon_capacity), nullptr,
                   GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), ribbon_data.data());
    const auto verts = static_cast<GLsizei>(ribbon_data.size() / kRibbonFloats);
    glDrawArrays(GL_TRIANGLES, 0, verts);
    triangles += verts / 3;
  }

  void buildParts(const SceneFrame& f, const Camera& cam) {
    parts.clear();
    PartStyle style;
    style.mass_marker = opt.mass_marker;
    style.mass_marker_rgb = opt.mass_marker_rgb;
    style.link_marker = opt.link_marker;
    style.link_marker_rgb = opt.link_marker_rgb;
    if (scene.payload_kind != PayloadKind::Rod) {  // ~1.5 px where the payload hangs
      const Eigen::Vector3d mid =
          0.5 * (f.sample.body.vehicles.front().p_attachment_W + f.sample.body.p_mass_W);
      const double mpp = mid.allFinite() ? cam.metresPerPixel(mid) : 0.0;
      if (std::isfinite(mpp)) style.line_min_diameter_m = std::min(1.5 * mpp, 0.2);
    }
    addVehicle(parts, f.sample, scene, f.rotor_angle_rad);
    addPayload(parts, f.sample, scene, mass_radius_m, style);
    addWindArrow(parts, f.sample, scene);
    if (f.ghost) addGhost(parts, f.sample, scene);
  }

  void render(const SceneFrame& f, const Camera& cam) {
    triangles = 0;
    const Eigen::Matrix4f vp = cam.viewProjection().cast<float>();
    const Eigen::Vector3f sun = Eigen::Vector3f(0.45f, -0.35f, 0.82f).normalized();
    glBindFramebuffer(GL_FRAMEBUFFER,
                      opt.antialias == Antialias::Msaa ? fbo.get() : opt.target_framebuffer);
    glViewport(0, 0, opt.width_px, opt.height_px);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    triangles += ground.draw(f, cam, vp);

    buildParts(f, cam);
    mesh.use();
    mesh.set("u_vp", vp);
    mesh.set("u_sun", sun);
    mesh.set("u_eye", Eigen::Vector3f(cam.eye_W().cast<float>()));
    triangles += box.draw(parts.boxes) + cylinder.draw(parts.cylinders) +
                 sphere.draw(parts.spheres) + cone.draw(parts.cones);
    drawSky(Eigen::Matrix4d(cam.viewProjection().inverse()).cast<float>(), sun);

    // Translucent: reference path, trail, ghost, rotor discs (depth-tested, no depth writes).
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    drawRibbons(f, cam, vp);
    mesh.use();
    triangles += box.draw(parts.ghost_boxes) + cylinder.draw(parts.ghost_cylinders) +
                 cylinder.draw(parts.discs);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    resolve(cam);
  }

  /// MSAA: resolve into the target framebuffer; FXAA: filter the meshes' rectangle.
  void resolve(const Camera& cam) {
    if (opt.antialias == Antialias::Msaa) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.get());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, opt.target_framebuffer);
      glBlitFramebuffer(0, 0, opt.width_px, opt.height_px, 0, 0, opt.width_px, opt.height_px,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, opt.target_framebuffer);
    } else if (opt.antialias == Antialias::Fxaa) {
      resolveFxaa(cam);
    }
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
      throw std::runtime_error("SceneRenderer: GL error 0x" + std::to_string(err));
    }
  }
};

SceneRenderer::SceneRenderer(const Options& options, const SceneInfo& scene) {
  if (options.width_px <= 0 || options.height_px <= 0) {
    throw std::invalid_argument("SceneRenderer: width_px and height_px must be > 0");
  }
  impl_ = std::make_unique<Impl>(options, scene);
}
SceneRenderer::~SceneRenderer() = default;
void SceneRenderer::render(const SceneFrame& frame, const Camera& camera) {
  impl_->render(frame, camera);
}
long SceneRenderer::lastTriangleCount() const {
  return impl_->triangles;
}
double SceneRenderer::massRadius_m() const {
  return impl_->mass_radius_m;
}

}  // namespace slungsim
