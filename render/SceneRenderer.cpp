#include "render/SceneRenderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/GlHandle.hpp"
#include "render/InstancedMesh.hpp"
#include "render/ShaderProgram.hpp"

namespace slungsim {

namespace {

const char* kFullscreenVs = R"(#version 330 core
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  gl_Position = vec4(p, 1.0, 1.0);
})";
// The view ray is linear in screen space for both projections: compute it per vertex.
const char* kSkyVs = R"(#version 330 core
uniform mat4 u_inv_vp;
out vec3 v_dir;
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  vec4 a = u_inv_vp * vec4(p, -1.0, 1.0);
  vec4 b = u_inv_vp * vec4(p, 1.0, 1.0);
  v_dir = b.xyz / b.w - a.xyz / a.w;
  gl_Position = vec4(p, 1.0, 1.0);
})";
const char* kSkyFs = R"(#version 330 core
in vec3 v_dir;
uniform vec3 u_sun;
out vec4 o_color;
void main() {
  vec3 d = normalize(v_dir);
  vec3 horizon = vec3(0.80, 0.86, 0.93), zenith = vec3(0.30, 0.50, 0.82);
  vec3 c = mix(horizon, zenith, pow(clamp(d.z, 0.0, 1.0), 0.55));
  c = mix(c, vec3(0.62, 0.66, 0.70), clamp(-d.z * 4.0, 0.0, 1.0));
  c += vec3(1.0, 0.92, 0.75) * pow(max(dot(d, u_sun), 0.0), 300.0);
  o_color = vec4(c, 1.0);
})";

const char* kPlaneVs = R"(#version 330 core
uniform mat4 u_vp;
uniform vec3 u_origin, u_half_u, u_half_v;
out vec3 v_p;
void main() {
  vec2 c = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1) * 2.0 - 1.0;
  v_p = u_origin + c.x * u_half_u + c.y * u_half_v;
  gl_Position = u_vp * vec4(v_p, 1.0);
})";
const char* kPlaneFs = R"(#version 330 core
in vec3 v_p;
uniform vec3 u_eye, u_axis_u, u_axis_v, u_base, u_fog;
uniform vec2 u_fog_range;
uniform vec4 u_blobs[2];
uniform float u_blob_on;
out vec4 o_color;
float grid(vec2 c, float spacing, float width_px) {
  vec2 g = c / spacing;
  vec2 fw = max(fwidth(g), vec2(1e-6));
  vec2 d = abs(fract(g - 0.5) - 0.5) / fw;
  float l = min(d.x, d.y);
  float fade = 1.0 - smoothstep(0.12, 0.45, max(fw.x, fw.y));
  return (1.0 - clamp(l - 0.5 * width_px + 0.5, 0.0, 1.0)) * fade;
}
float axisLine(float c, float width_px) {
  float fw = max(fwidth(c), 1e-6);
  return 1.0 - clamp(abs(c) / fw - 0.5 * width_px + 0.5, 0.0, 1.0);
}
void main() {
  vec2 c = vec2(dot(v_p, u_axis_u), dot(v_p, u_axis_v));
  vec2 tile = floor(c / 5.0);
  vec3 col = u_base * (mod(tile.x + tile.y, 2.0) < 0.5 ? 1.0 : 0.94);
  col = mix(col, col * 0.62, grid(c, 1.0, 1.2));
  col = mix(col, col * 0.40, grid(c, 5.0, 2.2));
  col = mix(col, vec3(0.80, 0.18, 0.15), axisLine(c.y, 2.5));  // the u axis (world x)
  col = mix(col, vec3(0.20, 0.60, 0.20), axisLine(c.x, 2.5));  // the v axis
  float shade = 1.0;
  for (int i = 0; i < 2; ++i) {
    float d = length(v_p.xy - u_blobs[i].xy) / max(u_blobs[i].z, 1e-3);
    shade *= 1.0 - u_blob_on * u_blobs[i].w * exp(-2.5 * d * d);
  }
  col *= shade;
  float dist = length(v_p - u_eye);
  col = mix(col, u_fog, smoothstep(u_fog_range.x, u_fog_range.y, dist));
  o_color = vec4(col, 1.0);
})";

const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 a_model;
layout(location = 6) in vec4 a_color;
layout(location = 7) in float a_unlit;
uniform mat4 u_vp;
out vec3 v_n;
out vec3 v_p;
out vec4 v_color;
flat out float v_unlit;
void main() {
  vec4 p = a_model * vec4(a_pos, 1.0);
  v_p = p.xyz;
  v_n = transpose(inverse(mat3(a_model))) * a_normal;
  v_color = a_color;
  v_unlit = a_unlit;
  gl_Position = u_vp * p;
})";
const char* kMeshFs = R"(#version 330 core
in vec3 v_n;
in vec3 v_p;
in vec4 v_color;
flat in float v_unlit;
uniform vec3 u_sun, u_eye;
out vec4 o_color;
void main() {
  if (v_unlit > 0.5) { o_color = v_color; return; }
  vec3 n = normalize(v_n);
  vec3 v = normalize(u_eye - v_p);
  if (dot(n, v) < 0.0) n = -n;
  float diff = max(dot(n, u_sun), 0.0);
  vec3 amb = mix(vec3(0.30, 0.28, 0.25), vec3(0.45, 0.52, 0.62), 0.5 + 0.5 * n.z);
  float spec = pow(max(dot(n, normalize(u_sun + v)), 0.0), 40.0) * 0.30;
  vec3 c = v_color.rgb * (amb + 0.80 * diff * vec3(1.0, 0.97, 0.90)) + vec3(spec);
  o_color = vec4(c, v_color.a);
})";

// Ribbons antialias their own edges: a_across is -1..1 across the (1 px wider) ribbon, and the
// coverage falls off over the outermost pixel.
const char* kRibbonVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_across;
uniform mat4 u_vp;
out vec4 v_color;
out float v_across;
void main() { v_color = a_color; v_across = a_across; gl_Position = u_vp * vec4(a_pos, 1.0); })";
const char* kRibbonFs = R"(#version 330 core
in vec4 v_color;
in float v_across;
out vec4 o_color;
void main() {
  float edge_px = (1.0 - abs(v_across)) / max(fwidth(v_across), 1e-6);
  o_color = vec4(v_color.rgb, v_color.a * clamp(edge_px, 0.0, 1.0));
})";

// The classic cheap FXAA (Lottes' "FXAA PC console"-style edge blur): 5 taps + 4 along the edge.
const char* kFxaaVs = kFullscreenVs;
const char* kFxaaFs = R"(#version 330 core
uniform sampler2D u_tex;
uniform vec2 u_rcp;
out vec4 o_color;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
  vec2 uv = gl_FragCoord.xy * u_rcp;
  ivec2 ip = ivec2(gl_FragCoord.xy);
  vec3 m = texelFetch(u_tex, ip, 0).rgb;
  vec3 nw = texelFetch(u_tex, ip + ivec2(-1, 1), 0).rgb;
  vec3 ne = texelFetch(u_tex, ip + ivec2(1, 1), 0).rgb;
  vec3 sw = texelFetch(u_tex, ip + ivec2(-1, -1), 0).rgb;
  vec3 se = texelFetch(u_tex, ip + ivec2(1, -1), 0).rgb;
  float lnw = luma(nw), lne = luma(ne), lsw = luma(sw), lse = luma(se), lm = luma(m);
  float lmin = min(lm, min(min(lnw, lne), min(lsw, lse)));
  float lmax = max(lm, max(max(lnw, lne), max(lsw, lse)));
  if (lmax - lmin < max(0.0312, lmax * 0.125)) { o_color = vec4(m, 1.0); return; }
  vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), ((lnw + lsw) - (lne + lse)));
  float reduce = max((lnw + lne + lsw + lse) * (0.25 / 8.0), 1.0 / 128.0);
  float rcp_min = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
  dir = clamp(dir * rcp_min, vec2(-8.0), vec2(8.0)) * u_rcp;
  vec3 a = 0.5 * (texture(u_tex, uv + dir * (1.0 / 3.0 - 0.5)).rgb +
                  texture(u_tex, uv + dir * (2.0 / 3.0 - 0.5)).rgb);
  vec3 b = a * 0.5 + 0.25 * (texture(u_tex, uv - dir * 0.5).rgb +
                             texture(u_tex, uv + dir * 0.5).rgb);
  float lb = luma(b);
  o_color = vec4((lb < lmin || lb > lmax) ? a : b, 1.0);
})";

Eigen::Matrix4f toGl(const Eigen::Matrix4d& m) {
  return m.cast<float>();
}

Eigen::Matrix4d trs(const Eigen::Vector3d& t, const Eigen::Matrix3d& R, const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = R * s.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m;
}

/// A part along the segment a -> b (the unit primitive's z axis), diameter `diameter`.
Eigen::Matrix4d segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double diameter,
                        bool centred) {
  const Eigen::Vector3d d = b - a;
  const double len = std::max(d.norm(), 1e-6);
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / len).toRotationMatrix();
  return trs(centred ? Eigen::Vector3d(0.5 * (a + b)) : a, R,
             Eigen::Vector3d(diameter, diameter, len));
}

MeshInstance inst(const Eigen::Matrix4d& m, const Eigen::Vector4f& rgba, float unlit = 0.0f) {
  MeshInstance i;
  i.model_W = m.cast<float>();
  i.rgba = rgba;
  i.unlit = unlit;
  return i;
}

}  // namespace

struct SceneRenderer::Impl {
  Options opt;
  SceneInfo scene;
  double mass_radius_m;
  std::vector<Eigen::Vector3d> reference_W;  // decimated

  ShaderProgram sky{"sky", kSkyVs, kSkyFs};
  ShaderProgram plane{"ground", kPlaneVs, kPlaneFs};
  ShaderProgram mesh{"mesh", kMeshVs, kMeshFs};
  ShaderProgram ribbon{"ribbon", kRibbonVs, kRibbonFs};
  ShaderProgram fxaa{"fxaa", kFxaaVs, kFxaaFs};
  InstancedMesh box{MeshData::box()};
  InstancedMesh cylinder{MeshData::cylinder(14)};
  InstancedMesh sphere{MeshData::sphere(16, 10)};
  InstancedMesh cone{MeshData::cone(14)};
  GlVertexArray empty_vao = makeVertexArray();
  GlVertexArray ribbon_vao = makeVertexArray();
  GlBuffer ribbon_vbo = makeBuffer();
  std::size_t ribbon_capacity = 0;

  // Off-screen targets: scene colour texture (FXAA) or multisampled renderbuffers (MSAA).
  GlFramebuffer fbo;
  GlTexture color_tex;
  GlRenderbuffer color_rb, depth_rb;

  std::vector<MeshInstance> boxes, cylinders, spheres, cones, discs;
  std::vector<float> ribbon_data;
  static constexpr int kRibbonFloats = 8;  // position, rgba, across
  long triangles = 0;

  Impl(const Options& o, const SceneInfo& s) : opt(o), scene(s) {
    mass_radius_m = s.mass_radius_m > 0.0 ? s.mass_radius_m : 0.03;
    const std::size_t n = s.reference_path_W.size(), max_points = 600;
    const std::size_t stride = n > max_points ? (n + max_points - 1) / max_points : 1;
    for (std::size_t i = 0; i < n; i += stride) reference_W.push_back(s.reference_path_W[i]);
    if (n > 0 && (n - 1) % stride != 0) reference_W.push_back(s.reference_path_W.back());

    glBindVertexArray(ribbon_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, ribbon_vbo.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kRibbonFloats * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kRibbonFloats * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, kRibbonFloats * sizeof(float),
                          reinterpret_cast<void*>(7 * sizeof(float)));
    glBindVertexArray(0);
    createTargets();
  }

  void createTargets() {
    if (opt.antialias == Antialias::None) return;
    if (opt.antialias == Antialias::Fxaa) {
      // The scene goes straight into the default framebuffer; the region around the meshes is
      // copied into this texture and filtered back (see resolveFxaa).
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
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_tex.get(),
                             0);
      const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("SceneRenderer: FXAA copy framebuffer incomplete (status 0x" +
                                 std::to_string(status) + ")");
      }
      return;
    }
    fbo = makeFramebuffer();
    depth_rb = makeRenderbuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    {
      GLint max_samples = 1;
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
      const int samples = std::clamp(opt.msaa_samples, 2, std::max(2, max_samples));
      color_rb = makeRenderbuffer();
      glBindRenderbuffer(GL_RENDERBUFFER, color_rb.get());
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, opt.width_px,
                                       opt.height_px);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                color_rb.get());
      glBindRenderbuffer(GL_RENDERBUFFER, depth_rb.get());
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, opt.width_px,
                                       opt.height_px);
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb.get());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("SceneRenderer: off-screen framebuffer incomplete (status 0x" +
                               std::to_string(status) + ")");
    }
  }

  void addVehicle(const SceneFrame& f) {
    const SimSample& s = f.sample;
    const Eigen::Matrix3d R = s.q_WB.toRotationMatrix();
    const Eigen::Vector3d p = s.body.p_vehicle_W;
    const double d = scene.arm_length_m, sc = d / 0.16;
    auto body = [&](const Eigen::Vector3d& t_B, const Eigen::Matrix3d& R_B,
                    const Eigen::Vector3d& size) { return trs(p + R * t_B, R * R_B, size); };
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const Eigen::Vector4f dark(0.16f, 0.17f, 0.19f, 1.0f), shell(0.25f, 0.28f, 0.33f, 1.0f);
    spheres.push_back(inst(body({0, 0, 0}, I, Eigen::Vector3d(0.11, 0.09, 0.05) * sc), shell));
    boxes.push_back(inst(body({0, 0, 0.022 * sc}, I, Eigen::Vector3d(0.07, 0.05, 0.012) * sc),
                         Eigen::Vector4f(0.95f, 0.45f, 0.10f, 1.0f)));
    boxes.push_back(inst(body({0, 0, 0}, I, {2.0 * d, 0.016 * sc, 0.012 * sc}), dark));
    boxes.push_back(inst(body({0, 0, 0}, I, {0.016 * sc, 2.0 * d, 0.012 * sc}), dark));
    const std::array<Eigen::Vector3d, 4> rotor_B = {
        Eigen::Vector3d(0, d, 0), Eigen::Vector3d(0, -d, 0), Eigen::Vector3d(-d, 0, 0),
        Eigen::Vector3d(d, 0, 0)};
    const double prop_r = 0.42 * d;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector4f hub = i == 3 ? Eigen::Vector4f(0.85f, 0.15f, 0.10f, 1.0f)
                                         : Eigen::Vector4f(0.40f, 0.42f, 0.45f, 1.0f);
      cylinders.push_back(inst(body(rotor_B[i] + Eigen::Vector3d(0, 0, 0.012 * sc), I,
                                    Eigen::Vector3d(0.03, 0.03, 0.032) * sc),
                               hub));
      const Eigen::Matrix3d spin =
          Eigen::AngleAxisd(f.rotor_angle_rad[i], Eigen::Vector3d::UnitZ()).toRotationMatrix();
      boxes.push_back(inst(body(rotor_B[i] + Eigen::Vector3d(0, 0, 0.03 * sc), spin,
                                {2.0 * prop_r, 0.016 * sc, 0.003 * sc}),
                           Eigen::Vector4f(0.92f, 0.92f, 0.95f, 1.0f)));
      const double w = std::abs(s.rotor_speed_rad_s[i]);
      const float alpha = static_cast<float>(0.06 + 0.22 * std::min(w / 1000.0, 1.0));
      discs.push_back(inst(body(rotor_B[i] + Eigen::Vector3d(0, 0, 0.03 * sc), I,
                                {2.0 * prop_r, 2.0 * prop_r, 0.002 * sc}),
                           Eigen::Vector4f(0.85f, 0.88f, 0.95f, alpha)));
    }
    // Rod and mass.
    const Eigen::Vector3d hinge = s.body.p_hinge_W, mass = s.body.p_mass_W;
    spheres.push_back(inst(trs(hinge, I, Eigen::Vector3d::Constant(0.022 * sc)), shell));
    cylinders.push_back(
        inst(segment(hinge, mass, 0.008, true), Eigen::Vector4f(0.72f, 0.72f, 0.75f, 1.0f)));
    if (opt.mass_marker) {
      spheres.push_back(inst(trs(mass, I, Eigen::Vector3d::Constant(2.0 * mass_radius_m)),
                             Eigen::Vector4f(opt.mass_marker_rgb.x(), opt.mass_marker_rgb.y(),
                                             opt.mass_marker_rgb.z(), 1.0f),
                             1.0f));
    } else {
      spheres.push_back(inst(trs(mass, I, Eigen::Vector3d::Constant(2.0 * mass_radius_m)),
                             Eigen::Vector4f(0.95f, 0.62f, 0.12f, 1.0f)));
    }
    // Wind at the vehicle: an arrow above it whose length follows the wind speed.
    const Eigen::Vector3d wind = s.aero.wind_vehicle_W;
    const double speed = wind.norm();
    if (speed > 0.05 && wind.allFinite()) {
      const double len = std::min(0.18 * speed, 3.0);
      const double head = std::min(0.10, 0.4 * len);
      const Eigen::Vector3d dir = wind / speed;
      const Eigen::Vector3d a =
          p + Eigen::Vector3d(0, 0, 0.22 + 0.5 * scene.rod_length_m) - 0.5 * len * dir;
      const Eigen::Vector3d b = a + (len - head) * dir;
      const Eigen::Vector4f col(0.15f, 0.70f, 0.95f, 1.0f);
      cylinders.push_back(inst(segment(a, b, 0.018, true), col));
      cones.push_back(inst(segment(b, b + head * dir, 0.06, false), col));
    }
  }

  void addRibbon(std::span<const Eigen::Vector3d> pts, const Camera& cam, double width_px,
                 const Eigen::Vector3f& rgb, float alpha_old, float alpha_new) {
    if (pts.size() < 2) return;
    const std::size_t n = pts.size();
    auto side = [&](std::size_t i) {
      const Eigen::Vector3d t =
          (pts[std::min(i + 1, n - 1)] - pts[i == 0 ? 0 : i - 1]).normalized();
      const Eigen::Vector3d view =
          cam.isOrthographic() ? cam.forward_W() : Eigen::Vector3d(pts[i] - cam.eye_W());
      Eigen::Vector3d sd = t.cross(view);
      if (sd.norm() < 1e-9) sd = t.unitOrthogonal();
      // 1 px wider than asked: the outermost half pixel on each side is the AA fringe.
      return Eigen::Vector3d(sd.normalized() *
                             (0.5 * (width_px + 1.0) * cam.metresPerPixel(pts[i])));
    };
    auto vtx = [&](const Eigen::Vector3d& p, float a, float across) {
      ribbon_data.insert(ribbon_data.end(),
                         {static_cast<float>(p.x()), static_cast<float>(p.y()),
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

  /// Window rectangle {x, y, w, h} (GL, bottom-up) that contains every mesh instance of this
  /// frame, grown by `pad_px` and clipped to the viewport; the whole viewport if a mesh may be
  /// behind the camera. Empty (w = 0) without meshes.
  std::array<int, 4> meshRect(const Camera& cam, int pad_px) const {
    const Eigen::Matrix4d vp = cam.viewProjection();
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    bool any = false;
    for (const auto* list : {&boxes, &cylinders, &spheres, &cones, &discs}) {
      // Unit primitives lie in [-0.5, 0.5]^3; cones in [-0.5, 0.5]^2 x [0, 1].
      const double z_lo = list == &cones ? 0.0 : -0.5, z_hi = z_lo + 1.0;
      for (const MeshInstance& m : *list) {
        const Eigen::Matrix4d mvp = vp * m.model_W.cast<double>();
        for (int i = 0; i < 8; ++i) {
          const Eigen::Vector4d clip =
              mvp * Eigen::Vector4d((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5,
                                    (i & 4) ? z_hi : z_lo, 1.0);
          if (!(clip.w() > 1e-6) || !clip.allFinite()) return {0, 0, opt.width_px, opt.height_px};
          const double px = (0.5 * clip.x() / clip.w() + 0.5) * opt.width_px;
          const double py = (0.5 * clip.y() / clip.w() + 0.5) * opt.height_px;
          x0 = std::min(x0, px);
          x1 = std::max(x1, px);
          y0 = std::min(y0, py);
          y1 = std::max(y1, py);
          any = true;
        }
      }
    }
    if (!any) return {0, 0, 0, 0};
    const int ix0 = static_cast<int>(std::clamp(std::floor(x0) - pad_px, 0.0, 1.0 * opt.width_px));
    const int iy0 = static_cast<int>(std::clamp(std::floor(y0) - pad_px, 0.0, 1.0 * opt.height_px));
    const int ix1 = static_cast<int>(std::clamp(std::ceil(x1) + pad_px, 0.0, 1.0 * opt.width_px));
    const int iy1 = static_cast<int>(std::clamp(std::ceil(y1) + pad_px, 0.0, 1.0 * opt.height_px));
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
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo.get());
    glBlitFramebuffer(in[0], in[1], in[0] + in[2], in[1] + in[3], in[0], in[1], in[0] + in[2],
                      in[1] + in[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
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

  void drawPlane(const Camera& cam, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                 const Eigen::Vector3d& v, double half, const Eigen::Vector3f& base, bool blobs,
                 const Eigen::Vector4f* blob_data) {
    plane.set("u_origin", Eigen::Vector3f(origin.cast<float>()));
    plane.set("u_half_u", Eigen::Vector3f((half * u).cast<float>()));
    plane.set("u_half_v", Eigen::Vector3f((half * v).cast<float>()));
    plane.set("u_axis_u", Eigen::Vector3f(u.cast<float>()));
    plane.set("u_axis_v", Eigen::Vector3f(v.cast<float>()));
    plane.set("u_base", base);
    plane.set("u_blob_on", blobs ? 1.0f : 0.0f);
    glUniform4fv(plane.uniform("u_blobs"), 2, blob_data->data());
    (void)cam;
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    triangles += 2;
  }

  void render(const SceneFrame& f, const Camera& cam) {
    triangles = 0;
    const Eigen::Matrix4f vp = toGl(cam.viewProjection());
    const Eigen::Matrix4f inv_vp = toGl(cam.viewProjection().inverse());
    const Eigen::Vector3f sun = Eigen::Vector3f(0.45f, -0.35f, 0.82f).normalized();
    const Eigen::Vector3f eye = cam.eye_W().cast<float>();

    glBindFramebuffer(GL_FRAMEBUFFER, opt.antialias == Antialias::Msaa ? fbo.get() : 0);
    glViewport(0, 0, opt.width_px, opt.height_px);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);

    // Ground (and the x–z backdrop of the side views).
    glBindVertexArray(empty_vao.get());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    const SimSample& s = f.sample;
    plane.use();
    plane.set("u_vp", vp);
    plane.set("u_eye", eye);
    plane.set("u_fog", Eigen::Vector3f(0.80f, 0.86f, 0.93f));
    plane.set("u_fog_range", Eigen::Vector2f(40.0f, 220.0f));
    std::array<Eigen::Vector4f, 2> blob_data;
    const double d = scene.arm_length_m;
    const double zv = std::max(s.body.p_vehicle_W.z(), 0.0),
                 zm = std::max(s.body.p_mass_W.z(), 0.0);
    blob_data[0] = Eigen::Vector4f(
        static_cast<float>(s.body.p_vehicle_W.x()), static_cast<float>(s.body.p_vehicle_W.y()),
        static_cast<float>(1.3 * d + 0.25 * zv), static_cast<float>(0.55 * std::exp(-zv / 6.0)));
    blob_data[1] = Eigen::Vector4f(static_cast<float>(s.body.p_mass_W.x()),
                                   static_cast<float>(s.body.p_mass_W.y()),
                                   static_cast<float>(2.0 * mass_radius_m + 0.25 * zm),
                                   static_cast<float>(0.45 * std::exp(-zm / 6.0)));
    const bool above = s.body.p_vehicle_W.z() > -0.01;
    const Eigen::Vector3d ground_c(std::round(cam.eye_W().x()), std::round(cam.eye_W().y()), 0.0);
    drawPlane(cam, ground_c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 400.0,
              Eigen::Vector3f(0.60f, 0.64f, 0.56f), above, blob_data.data());
    if (f.xz_backdrop) {
      const Eigen::Vector3d back_c(std::round(s.body.p_vehicle_W.x()), s.body.p_vehicle_W.y() + 8.0,
                                   0.0);
      drawPlane(cam, back_c, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 300.0,
                Eigen::Vector3f(0.86f, 0.89f, 0.93f), false, blob_data.data());
    }

    // Opaque parts, instanced per primitive.
    boxes.clear();
    cylinders.clear();
    spheres.clear();
    cones.clear();
    discs.clear();
    addVehicle(f);
    mesh.use();
    mesh.set("u_vp", vp);
    mesh.set("u_sun", sun);
    mesh.set("u_eye", eye);
    triangles +=
        box.draw(boxes) + cylinder.draw(cylinders) + sphere.draw(spheres) + cone.draw(cones);

    // Sky: one full-screen triangle at the far plane, only where nothing was drawn (early z).
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glBindVertexArray(empty_vao.get());
    sky.use();
    sky.set("u_inv_vp", inv_vp);
    sky.set("u_sun", sun);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    triangles += 1;

    // Translucent: reference path, trail, rotor discs (depth-tested, no depth writes).
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    ribbon_data.clear();
    addRibbon(reference_W, cam, 2.5, Eigen::Vector3f(0.10f, 0.55f, 0.95f), 0.75f, 0.75f);
    addRibbon(f.trail_W, cam, 3.5, Eigen::Vector3f(1.0f, 0.80f, 0.15f), 0.15f, 0.95f);
    if (!ribbon_data.empty()) {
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
    mesh.use();
    triangles += cylinder.draw(discs);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);

    // Resolve into the default framebuffer.
    if (opt.antialias == Antialias::Msaa) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.get());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, opt.width_px, opt.height_px, 0, 0, opt.width_px, opt.height_px,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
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
