#pragma once
// Glyphs rasterised by FreeType into one 8-bit coverage atlas (CPU side; Hud uploads it).
// Covers printable ASCII plus the few symbols the HUD uses (α β ° · – ±).

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace slungsim {

class FontAtlas {
 public:
  struct Glyph {
    int x = 0, y = 0, w = 0, h = 0;    ///< rectangle in the atlas [px]
    int bearing_x = 0, bearing_y = 0;  ///< pen -> top-left of the bitmap (y up) [px]
    int advance = 0;                   ///< [px]
  };

  /// Throws std::runtime_error if the font cannot be loaded.
  FontAtlas(const std::string& font_path, int pixel_size);

  const Glyph* glyph(char32_t codepoint) const;
  int width_px() const { return width_; }
  int height_px() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  ///< row 0 at the top
  int ascender_px() const { return ascender_; }
  int lineHeight_px() const { return line_height_; }
  /// A fully covered texel (for solid rectangles drawn through the same shader).
  int solidX() const { return 0; }
  int solidY() const { return 0; }
  /// Width of a UTF-8 string [px].
  int textWidth_px(std::string_view utf8) const;

  /// Decodes UTF-8 (invalid bytes become U+FFFD, which has no glyph and is skipped).
  static std::u32string decodeUtf8(std::string_view utf8);

 private:
  int width_ = 512, height_ = 0;
  int ascender_ = 0, line_height_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::unordered_map<char32_t, Glyph> glyphs_;
};

}  // namespace slungsim
