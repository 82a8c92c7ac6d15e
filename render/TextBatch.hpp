#pragma once
// Text and flat rectangles in pixel coordinates (y down), batched into one draw call per font
// atlas: the HUD's plumbing. FreeType glyphs come from FontAtlas; rectangles sample the atlas'
// blank corner. Requires a current GL 3.3+ core context that outlives this object. Include only
// from render/*.cpp.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "render/FontAtlas.hpp"
#include "render/GlHandle.hpp"
#include "render/ShaderProgram.hpp"

namespace slungsim {

class TextBatch {
 public:
  TextBatch();
  /// Uploads a font's atlas; returns its index for the calls below.
  int addFont(const FontAtlas& font);
  /// Sets up the target framebuffer, viewport, blending and program for this frame.
  void begin(unsigned framebuffer, int width_px, int height_px);
  /// A filled rectangle (x0, y0)-(x1, y1) in colour `rgba`.
  void rect(int font, float x0, float y0, float x1, float y1, const Eigen::Vector4f& rgba);
  /// Text with its baseline at y; returns the x after the last glyph.
  float text(int font, std::string_view s, float x, float y, const Eigen::Vector4f& rgba);
  /// Draws what was queued for `font`.
  void flush(int font);
  /// Restores depth writes, no blending.
  void end();

 private:
  struct Font {
    const FontAtlas* atlas;
    GlTexture texture;
    std::vector<float> verts;
  };
  void quad(Font& f, float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
            const Eigen::Vector4f& c);

  ShaderProgram program_;
  GlVertexArray vao_;
  GlBuffer vbo_;
  std::size_t capacity_ = 0;
  std::vector<Font> fonts_;
};

}  // namespace slungsim
