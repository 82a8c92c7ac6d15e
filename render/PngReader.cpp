#include "render/PngReader.hpp"

#include <png.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace slungsim {

Image readPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error("readPng '" + path + "': " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error("readPng '" + path + "': " + message);
  }
  return image;
}

ImageDifference compareImages(const Image& a, const Image& b, int tolerance) {
  if (a.width_px != b.width_px || a.height_px != b.height_px) {
    throw std::invalid_argument("compareImages: sizes differ (" + std::to_string(a.width_px) + "x" +
                                std::to_string(a.height_px) + " vs " + std::to_string(b.width_px) +
                                "x" + std::to_string(b.height_px) + ")");
  }
  ImageDifference d;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.rgba[i + c] - b.rgba[i + c]));
    d.max_channel_diff = std::max(d.max_channel_diff, worst);
    if (worst > tolerance) ++d.pixels_over_tolerance;
  }
  return d;
}

}  // namespace slungsim
