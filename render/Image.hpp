#pragma once
// An 8-bit RGBA image, rows top to bottom (row 0 is the top of the picture).

#include <cstdint>
#include <vector>

namespace slungsim {

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgba;  ///< width_px * height_px * 4 bytes, top row first

  void resize(int width, int height) {
    width_px = width;
    height_px = height;
    rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u);
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px) +
                          static_cast<std::size_t>(x)) *
                             4u;
  }
};

}  // namespace slungsim
