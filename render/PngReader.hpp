#pragma once
// Reads a PNG (any colour type libpng handles) into an 8-bit RGBA Image, top row first: what
// tests compare frames with (FrameWriter writes them).

#include <string>

#include "render/Image.hpp"

namespace slungsim {

/// Throws std::runtime_error naming the file and libpng's message.
Image readPng(const std::string& path);

/// The largest per-channel difference between two images of one size over R, G, B (alpha is
/// ignored), and how many pixels differ by more than `tolerance` in any channel. Throws
/// std::invalid_argument if the sizes differ.
struct ImageDifference {
  int max_channel_diff = 0;
  long pixels_over_tolerance = 0;
};
ImageDifference compareImages(const Image& a, const Image& b, int tolerance);

}  // namespace slungsim
