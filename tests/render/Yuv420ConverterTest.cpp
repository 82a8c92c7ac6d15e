// Yuv420Converter: BT.601 limited range, luma per pixel, chroma filtered 2:1 with the tent
// 1/8 3/8 3/8 1/8 over columns 2i-1 .. 2i+2 (libswscale's full-chroma input, see the header).

#include "render/Yuv420Converter.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace slungsim {
namespace {

constexpr int kWidth = 32, kHeight = 4, kRedColumn = 12;

/// Grey (128, 128, 128) with one red (255, 128, 128) column.
std::vector<std::uint8_t> greyWithRedColumn() {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(y) * kWidth + x)];
      p[0] = x == kRedColumn ? 255 : 128;
      p[1] = p[2] = 128;
      p[3] = 255;
    }
  }
  return rgba;
}

// BT.601 limited range: Y = 16 + 219/255 (0.299 R + 0.587 G + 0.114 B),
// Cr = 128 + 224/255 (0.5 R - 0.418688 G - 0.081312 B). libswscale computes them in fixed point
// (15-bit coefficients) and rounds to 8 bits: within 1 level of the closed form (0.5 of rounding
// plus a fixed-point error far below that).
constexpr double kTolerance = 1.0;

TEST(Yuv420ConverterTest, LumaPerPixelAndChromaTheTwoToOneTent) {
  const std::vector<std::uint8_t> rgba = greyWithRedColumn();
  std::vector<std::uint8_t> y(kWidth * kHeight), u(kWidth * kHeight / 4), v(kWidth * kHeight / 4);
  std::uint8_t* const planes[3] = {y.data(), u.data(), v.data()};
  const int strides[3] = {kWidth, kWidth / 2, kWidth / 2};
  Yuv420Converter(kWidth, kHeight).convert(rgba.data(), planes, strides);

  const double y_grey = 16.0 + 219.0 / 255.0 * 128.0;
  const double y_red = 16.0 + 219.0 / 255.0 * (0.299 * 255 + 0.587 * 128 + 0.114 * 128);
  for (int x = 0; x < kWidth; ++x) {
    EXPECT_NEAR(y[kWidth + x], x == kRedColumn ? y_red : y_grey, kTolerance) << "x " << x;
  }
  // The red column's chroma excess over grey, shared by the chroma columns whose taps reach it:
  // column 12 = 2i for i = 6 (weight 3/8) and 2i + 2 for i = 5 (weight 1/8). A box over the pair
  // 2i, 2i+1 would put 1/2 into i = 6 and none into i = 5.
  const double excess = 224.0 / 255.0 * 0.5 * (255 - 128);
  const double weights[] = {0.0, 0.0, 0.0, 0.0, 0.0, 1.0 / 8, 3.0 / 8, 0.0, 0.0, 0.0};
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(v[kWidth / 2 + i], 128.0 + weights[i] * excess, kTolerance)
        << "chroma column " << i;
    EXPECT_NEAR(u[kWidth / 2 + i], 128.0 - weights[i] * 224.0 / 255.0 * 0.168736 * 127, kTolerance)
        << "chroma column " << i;
  }
}

}  // namespace
}  // namespace slungsim
