#include "render/FontAtlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

namespace slungsim {

namespace {
struct LibraryDeleter {
  void operator()(FT_Library lib) const { FT_Done_FreeType(lib); }
};
struct FaceDeleter {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};
using LibraryPtr = std::unique_ptr<std::remove_pointer_t<FT_Library>, LibraryDeleter>;
using FacePtr = std::unique_ptr<std::remove_pointer_t<FT_Face>, FaceDeleter>;

/// One rasterised glyph, before it has its place in the atlas.
struct Bitmap {
  char32_t cp;
  FontAtlas::Glyph g;
  std::vector<std::uint8_t> px;  ///< g.w * g.h coverage bytes, row 0 at the top
};

LibraryPtr initFreeType() {
  FT_Library raw_lib = nullptr;
  if (FT_Init_FreeType(&raw_lib)) throw std::runtime_error("FontAtlas: FT_Init_FreeType failed");
  return LibraryPtr(raw_lib);
}

/// The face of `font_path`, set to `pixel_size`.
FacePtr loadFace(FT_Library lib, const std::string& font_path, int pixel_size) {
  FT_Face raw_face = nullptr;
  if (FT_New_Face(lib, font_path.c_str(), 0, &raw_face)) {
    throw std::runtime_error("FontAtlas: cannot load font '" + font_path +
                             "' (install fonts-dejavu-core or set RenderConfig::font_path)");
  }
  FacePtr face(raw_face);
  FT_Set_Pixel_Sizes(face.get(), 0, static_cast<FT_UInt>(pixel_size));
  return face;
}

/// Printable ASCII, then the HUD's symbols.
std::u32string atlasCodepoints() {
  std::u32string codepoints;
  for (char32_t c = 32; c < 127; ++c) codepoints.push_back(c);
  codepoints += U"αβ°·–±";
  return codepoints;
}

/// The glyphs of `codepoints` the face has, in order (one it cannot render is left out).
std::vector<Bitmap> rasterise(FT_Face face, const std::u32string& codepoints) {
  std::vector<Bitmap> bitmaps;
  for (char32_t cp : codepoints) {
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot slot = face->glyph;
    Bitmap b;
    b.cp = cp;
    b.g.w = static_cast<int>(slot->bitmap.width);
    b.g.h = static_cast<int>(slot->bitmap.rows);
    b.g.bearing_x = slot->bitmap_left;
    b.g.bearing_y = slot->bitmap_top;
    b.g.advance = static_cast<int>(slot->advance.x >> 6);
    b.px.resize(static_cast<std::size_t>(b.g.w * b.g.h));
    for (int r = 0; r < b.g.h; ++r) {
      std::copy_n(slot->bitmap.buffer + r * slot->bitmap.pitch, b.g.w, b.px.begin() + r * b.g.w);
    }
    bitmaps.push_back(std::move(b));
  }
  return bitmaps;
}

/// Shelf packing into rows of `width` px, one px apart, after the 2x2 solid texels at (0, 0):
/// sets each glyph's x, y; returns the atlas height, the power of two that holds every shelf.
int packShelves(std::vector<Bitmap>& bitmaps, int width) {
  int x = 4, y = 0, shelf = 4;
  for (auto& b : bitmaps) {
    if (x + b.g.w + 1 > width) {
      x = 0;
      y += shelf + 1;
      shelf = 0;
    }
    b.g.x = x;
    b.g.y = y;
    x += b.g.w + 1;
    shelf = std::max(shelf, b.g.h);
  }
  int height = 1;
  while (height < y + shelf + 1) height *= 2;
  return height;
}

/// The atlas's coverage: the solid texels, then every packed glyph at its place.
std::vector<std::uint8_t> compose(const std::vector<Bitmap>& bitmaps, int width, int height) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width * height), 0);
  pixels[0] = pixels[1] = pixels[static_cast<std::size_t>(width)] =
      pixels[static_cast<std::size_t>(width) + 1] = 255;
  for (const auto& b : bitmaps) {
    for (int r = 0; r < b.g.h; ++r) {
      std::copy_n(b.px.begin() + r * b.g.w, b.g.w, pixels.begin() + (b.g.y + r) * width + b.g.x);
    }
  }
  return pixels;
}
}  // namespace

std::u32string FontAtlas::decodeUtf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size() + (extra == 0 ? 1 : 0)) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : (c & (0x3F >> extra));
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((cc & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

FontAtlas::FontAtlas(const std::string& font_path, int pixel_size) {
  if (pixel_size < 4 || pixel_size > 256) {
    throw std::invalid_argument("FontAtlas: pixel_size must be in 4..256");
  }
  const LibraryPtr lib = initFreeType();
  const FacePtr face = loadFace(lib.get(), font_path, pixel_size);
  ascender_ = static_cast<int>(face->size->metrics.ascender >> 6);
  line_height_ = static_cast<int>(face->size->metrics.height >> 6);
  std::vector<Bitmap> bitmaps = rasterise(face.get(), atlasCodepoints());
  height_ = packShelves(bitmaps, width_);
  pixels_ = compose(bitmaps, width_, height_);
  for (const Bitmap& b : bitmaps) glyphs_.emplace(b.cp, b.g);
}

const FontAtlas::Glyph* FontAtlas::glyph(char32_t cp) const {
  auto it = glyphs_.find(cp);
  return it == glyphs_.end() ? nullptr : &it->second;
}

int FontAtlas::textWidth_px(std::string_view utf8) const {
  int w = 0;
  for (char32_t cp : decodeUtf8(utf8)) {
    if (const Glyph* g = glyph(cp)) w += g->advance;
  }
  return w;
}

}  // namespace slungsim
