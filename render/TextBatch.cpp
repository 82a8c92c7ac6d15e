#include "render/TextBatch.hpp"

#include <cmath>

#include "render/ShaderSources.hpp"  // generated from render/shaders/

namespace slungsim {

TextBatch::TextBatch()
    : program_("hud", shaders::text_vert, shaders::text_frag),
      vao_(makeVertexArray()),
      vbo_(makeBuffer()) {
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  for (int i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                        reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                        reinterpret_cast<void*>(4 * sizeof(float)));
  glBindVertexArray(0);
  fonts_.reserve(4);
}

int TextBatch::addFont(const FontAtlas& f) {
  fonts_.push_back(Font{&f, makeTexture(), {}});
  glBindTexture(GL_TEXTURE_2D, fonts_.back().texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, f.width_px(), f.height_px(), 0, GL_RED, GL_UNSIGNED_BYTE,
               f.pixels().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return static_cast<int>(fonts_.size()) - 1;
}

void TextBatch::begin(unsigned framebuffer, int width_px, int height_px) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width_px, height_px);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  program_.use();
  program_.set("u_size",
               Eigen::Vector2f(static_cast<float>(width_px), static_cast<float>(height_px)));
  program_.set("u_atlas", 0);
}

void TextBatch::quad(Font& f, float x0, float y0, float x1, float y1, float u0, float v0, float u1,
                     float v1, const Eigen::Vector4f& c) {
  const float q[6][4] = {{x0, y0, u0, v0}, {x1, y0, u1, v0}, {x1, y1, u1, v1},
                         {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x0, y1, u0, v1}};
  for (const auto& v : q)
    f.verts.insert(f.verts.end(), {v[0], v[1], v[2], v[3], c[0], c[1], c[2], c[3]});
}

void TextBatch::rect(int font, float x0, float y0, float x1, float y1,
                     const Eigen::Vector4f& rgba) {
  Font& f = fonts_.at(static_cast<std::size_t>(font));
  const float u = 0.5f / f.atlas->width_px(), v = 0.5f / f.atlas->height_px();
  quad(f, x0, y0, x1, y1, u, v, u, v, rgba);
}

float TextBatch::text(int font, std::string_view s, float x, float y, const Eigen::Vector4f& rgba) {
  Font& f = fonts_.at(static_cast<std::size_t>(font));
  const FontAtlas& a = *f.atlas;
  for (char32_t cp : FontAtlas::decodeUtf8(s)) {
    const FontAtlas::Glyph* g = a.glyph(cp);
    if (!g) continue;
    if (g->w > 0 && g->h > 0) {
      const float gx = std::round(x) + g->bearing_x, gy = std::round(y) - g->bearing_y;
      quad(f, gx, gy, gx + g->w, gy + g->h, static_cast<float>(g->x) / a.width_px(),
           static_cast<float>(g->y) / a.height_px(), static_cast<float>(g->x + g->w) / a.width_px(),
           static_cast<float>(g->y + g->h) / a.height_px(), rgba);
    }
    x += static_cast<float>(g->advance);
  }
  return x;
}

void TextBatch::flush(int font) {
  Font& f = fonts_.at(static_cast<std::size_t>(font));
  if (f.verts.empty()) return;
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  const std::size_t bytes = f.verts.size() * sizeof(float);
  if (bytes > capacity_) {
    capacity_ = 2 * bytes;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), f.verts.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, f.texture.get());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(f.verts.size() / 8));
  f.verts.clear();
}

void TextBatch::end() {
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
}

}  // namespace slungsim
