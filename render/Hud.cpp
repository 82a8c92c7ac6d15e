#include "render/Hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "render/FontAtlas.hpp"
#include "render/GlHandle.hpp"
#include "render/ShaderProgram.hpp"

namespace slungsim {

namespace {
const char* kTextVs = R"(#version 330 core
layout(location = 0) in vec2 a_px;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_size;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_px.x / u_size.x * 2.0 - 1.0, 1.0 - a_px.y / u_size.y * 2.0, 0.0, 1.0);
})";
const char* kTextFs = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 o_color;
void main() { o_color = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r); })";

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
}  // namespace

std::string Hud::defaultFontPath() {
  return SLUNGSIM_HUD_FONT;
}

std::vector<std::string> Hud::panelLines(const SimSample& s) {
  const double deg = 180.0 / std::numbers::pi;
  return {format("t       %.2f s", s.t_s), format("speed  %.2f m/s", s.body.v_vehicle_W.norm()),
          format("alt      %.2f m", s.body.p_vehicle_W.z()),
          format("α        %+.1f°", s.alpha_rad * deg),
          format("wind   %.1f m/s", s.aero.wind_vehicle_W.norm())};
}

struct Hud::Impl {
  int width, height;
  FontAtlas font;
  FontAtlas small;
  ShaderProgram program{"hud", kTextVs, kTextFs};
  GlTexture atlas_tex = makeTexture(), small_tex = makeTexture();
  GlVertexArray vao = makeVertexArray();
  GlBuffer vbo = makeBuffer();
  std::size_t capacity = 0;
  std::vector<float> verts;

  Impl(int w, int h, const std::string& path)
      : width(w),
        height(h),
        font(path, std::clamp(h / 30, 9, 64)),
        small(path, std::clamp(h / 44, 8, 48)) {
    upload(atlas_tex, font);
    upload(small_tex, small);
    glBindVertexArray(vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
    for (int i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                          reinterpret_cast<void*>(2 * sizeof(float)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                          reinterpret_cast<void*>(4 * sizeof(float)));
    glBindVertexArray(0);
  }

  static void upload(GlTexture& tex, const FontAtlas& f) {
    glBindTexture(GL_TEXTURE_2D, tex.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, f.width_px(), f.height_px(), 0, GL_RED, GL_UNSIGNED_BYTE,
                 f.pixels().data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  void quad(const FontAtlas& f, float x0, float y0, float x1, float y1, float u0, float v0,
            float u1, float v1, const float* c) {
    const float q[6][4] = {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x1, y1, u1, v1},
                           {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x0, y1, u0, v1}};
    (void)f;
    for (const auto& v : q)
      verts.insert(verts.end(), {v[0], v[1], v[2], v[3], c[0], c[1], c[2], c[3]});
  }
  void rect(const FontAtlas& f, float x0, float y0, float x1, float y1, const float* c) {
    const float u = 0.5f / f.width_px(), v = 0.5f / f.height_px();
    quad(f, x0, y0, x1, y1, u, v, u, v, c);
  }
  /// Text with its baseline at y (pixels, y down).
  void text(const FontAtlas& f, std::string_view s, float x, float y, const float* c) {
    for (char32_t cp : FontAtlas::decodeUtf8(s)) {
      const FontAtlas::Glyph* g = f.glyph(cp);
      if (!g) continue;
      if (g->w > 0 && g->h > 0) {
        const float gx = std::round(x) + g->bearing_x, gy = std::round(y) - g->bearing_y;
        quad(f, gx, gy, gx + g->w, gy + g->h, static_cast<float>(g->x) / f.width_px(),
             static_cast<float>(g->y) / f.height_px(),
             static_cast<float>(g->x + g->w) / f.width_px(),
             static_cast<float>(g->y + g->h) / f.height_px(), c);
      }
      x += static_cast<float>(g->advance);
    }
  }
  void flush(GlTexture& tex) {
    if (verts.empty()) return;
    glBindVertexArray(vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
    const std::size_t bytes = verts.size() * sizeof(float);
    if (bytes > capacity) {
      capacity = 2 * bytes;
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), verts.data());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex.get());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(verts.size() / 8));
    verts.clear();
  }

  void draw(const SimSample& s, const SceneInfo& scene, const Camera& cam,
            std::string_view camera_name) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    program.use();
    program.set("u_size", Eigen::Vector2f(static_cast<float>(width), static_cast<float>(height)));
    program.set("u_atlas", 0);

    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const float panel[4] = {0.05f, 0.07f, 0.10f, 0.55f};
    const float dim[4] = {0.10f, 0.12f, 0.16f, 0.95f};
    const float pad = std::round(0.4f * font.lineHeight_px());
    const float lh = static_cast<float>(font.lineHeight_px());

    // Distance markers on the x axis (small font): every 5 m in view.
    const Eigen::Vector3d e = cam.eye_W();
    const int x_lo = static_cast<int>(std::floor((e.x() - 60.0) / 5.0)) * 5;
    for (int x = x_lo; x <= x_lo + 120; x += 5) {
      const Eigen::Vector3d p(x, 0.0, 0.0);
      if ((p - e).norm() > 60.0) continue;
      const auto px = cam.project_px(p);
      if (!px || px->x() < 0 || px->x() > width || px->y() < 0 || px->y() > height) continue;
      const std::string label = std::to_string(x) + " m";
      const float w = static_cast<float>(small.textWidth_px(label));
      text(small, label, static_cast<float>(px->x()) - 0.5f * w, static_cast<float>(px->y()) - 4.0f,
           dim);
    }
    flush(small_tex);

    // Panel, top-left.
    const auto lines = panelLines(s);
    int wmax = 0;
    for (const auto& l : lines) wmax = std::max(wmax, font.textWidth_px(l));
    rect(font, pad, pad, pad + 2 * pad + wmax, pad + 2 * pad + lh * lines.size() - 0.2f * lh,
         panel);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      text(font, lines[i], 2 * pad, 2 * pad + font.ascender_px() + lh * i - 0.1f * lh, white);
    }
    // Names, top-right.
    const std::string title = scene.scenario_name.empty() ? "slungsim" : scene.scenario_name;
    const std::string sub =
        (scene.controller_name.empty() ? std::string("controller ?") : scene.controller_name) +
        " · " + std::string(camera_name) + " camera";
    const float tw = static_cast<float>(std::max(font.textWidth_px(title), font.textWidth_px(sub)));
    const float x0 = width - pad - 2 * pad - tw;
    rect(font, x0, pad, width - pad, pad + 2 * pad + 2 * lh - 0.2f * lh, panel);
    text(font, title, x0 + pad, 2 * pad + font.ascender_px() - 0.1f * lh, white);
    text(font, sub, x0 + pad, 2 * pad + font.ascender_px() + 0.9f * lh, white);
    flush(atlas_tex);

    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindVertexArray(0);
  }
};

Hud::Hud(int width_px, int height_px, const std::string& font_path)
    : impl_(std::make_unique<Impl>(width_px, height_px,
                                   font_path.empty() ? defaultFontPath() : font_path)) {}
Hud::~Hud() = default;
void Hud::draw(const SimSample& sample, const SceneInfo& scene, const Camera& camera,
               std::string_view camera_name) {
  impl_->draw(sample, scene, camera, camera_name);
}

}  // namespace slungsim
