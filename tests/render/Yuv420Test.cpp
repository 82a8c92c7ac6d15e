// rgbaToYuv420p (VideoEncoder's RGBA -> yuv420p conversion) against two references: the BT.601
// limited-range closed form for flat colours, and libswscale's SWS_BILINEAR conversion (what
// VideoEncoder used before) for noise and hard edges.

#include <gtest/gtest.h>

extern "C" {
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "render/VideoEncoder.hpp"

namespace slungsim {
namespace {

struct Planes {
  int w, h;
  std::vector<std::uint8_t> y, u, v;
  Planes(int width, int height)
      : w(width),
        h(height),
        y(static_cast<std::size_t>(width) * height),
        u(static_cast<std::size_t>(width / 2) * (height / 2)),
        v(u.size()) {}
};

Planes convert(const std::vector<std::uint8_t>& rgba, int w, int h) {
  Planes p(w, h);
  rgbaToYuv420p(rgba.data(), 4 * w, w, h, p.y.data(), w, p.u.data(), w / 2, p.v.data(), w / 2);
  return p;
}

Planes swscale(const std::vector<std::uint8_t>& rgba, int w, int h) {
  Planes p(w, h);
  SwsContext* sws = sws_getContext(w, h, AV_PIX_FMT_RGBA, w, h, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                                   nullptr, nullptr, nullptr);
  EXPECT_NE(sws, nullptr);
  const std::uint8_t* src[1] = {rgba.data()};
  const int src_stride[1] = {4 * w};
  std::uint8_t* dst[3] = {p.y.data(), p.u.data(), p.v.data()};
  const int dst_stride[3] = {w, w / 2, w / 2};
  sws_scale(sws, src, src_stride, 0, h, dst, dst_stride);
  sws_freeContext(sws);
  return p;
}

int maxDiff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

std::vector<std::uint8_t> flat(int w, int h, int r, int g, int b) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = static_cast<std::uint8_t>(r);
    rgba[i + 1] = static_cast<std::uint8_t>(g);
    rgba[i + 2] = static_cast<std::uint8_t>(b);
    rgba[i + 3] = 255;
  }
  return rgba;
}

// Flat colours: every sample is the closed form Y = 16 + 219/255 (0.299 R + 0.587 G + 0.114 B),
// Cb = 128 + 224/255 (B - Y') / 1.772, Cr = 128 + 224/255 (R - Y') / 1.402 (Y' = 0.299 R + ...),
// rounded. The fixed-point coefficients (2^-15) are off by at most 2^-16 each, i.e. at most
// 3 * 255 * 2^-16 = 0.012 of a level, so only a value within 0.012 of a .5 could round the
// other way: the test colours avoid that (red's Y, 81.481, is the closest: 0.019).
TEST(Yuv420Test, FlatColoursAreTheBt601LimitedRangeClosedForm) {
  const double kFixError = 3.0 * 255.0 / 65536.0;
  const int w = 16, h = 8;
  const int colours[][3] = {{0, 0, 0},     {255, 255, 255}, {255, 0, 0},
                            {0, 255, 0},   {0, 0, 255},     {128, 128, 128},
                            {200, 30, 90}, {12, 180, 240},  {153, 163, 143}};
  for (const auto& c : colours) {
    const double yp = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
    const double y = 16.0 + 219.0 / 255.0 * yp;
    const double cb = 128.0 + 224.0 / 255.0 * (c[2] - yp) / 1.772;
    const double cr = 128.0 + 224.0 / 255.0 * (c[0] - yp) / 1.402;
    for (double exact : {y, cb, cr}) {
      ASSERT_GT(std::abs(exact - std::floor(exact) - 0.5), kFixError) << "ambiguous test colour";
    }
    const Planes p = convert(flat(w, h, c[0], c[1], c[2]), w, h);
    for (auto s : p.y)
      ASSERT_EQ(s, std::lround(y)) << c[0] << "," << c[1] << "," << c[2] << " Y " << y;
    for (auto s : p.u)
      ASSERT_EQ(s, std::lround(cb)) << c[0] << "," << c[1] << "," << c[2] << " Cb " << cb;
    for (auto s : p.v)
      ASSERT_EQ(s, std::lround(cr)) << c[0] << "," << c[1] << "," << c[2] << " Cr " << cr;
  }
}

// Noise and hard edges (the worst case for a filter): within 1 of libswscale in every sample.
// Both compute the same filter (luma per pixel; chroma the mean of each pixel pair, tent
// 1,3,3,1 / 8 over rows 2k-1..2k+2, edges repeated); this one rounds once from 2^-15 fixed
// point, libswscale rounds to 15-bit intermediates between its passes and its coefficients to
// 2^-14 or 2^-15: each result is within 0.5 + 0.05 of the exact value, so the two differ by at
// most 1. A different filter fails: a 2x2 box average for chroma differs by up to 11 on frames.
TEST(Yuv420Test, NoiseAndEdgesMatchSwscaleBilinearWithinOne) {
  const int w = 320, h = 180;
  std::vector<std::uint8_t> noise(static_cast<std::size_t>(w) * h * 4);
  unsigned state = 12345u;
  for (auto& byte : noise) {
    state = state * 1103515245u + 12345u;
    byte = static_cast<std::uint8_t>(state >> 16);
  }
  std::vector<std::uint8_t> edges = flat(w, h, 20, 24, 30);  // dark, with white/red bars
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = edges.data() + 4 * (static_cast<std::size_t>(y) * w + x);
      if ((x / 3 + y / 5) % 4 == 0) p[0] = p[1] = p[2] = 255;
      if ((x / 7) % 5 == 1 && y % 3 == 0) p[0] = 255, p[1] = p[2] = 0;
    }
  }
  for (const auto* img : {&noise, &edges}) {
    const Planes a = convert(*img, w, h), b = swscale(*img, w, h);
    EXPECT_LE(maxDiff(a.y, b.y), 1);
    EXPECT_LE(maxDiff(a.u, b.u), 1);
    EXPECT_LE(maxDiff(a.v, b.v), 1);
  }
}

// Strides wider than the rows (libavcodec pads its planes) leave the padding alone.
TEST(Yuv420Test, HonoursStrides) {
  const int w = 6, h = 4, ys = 16, cs = 8, rs = 4 * w + 12;
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(rs) * h, 255);  // white
  std::vector<std::uint8_t> y(static_cast<std::size_t>(ys) * h, 7), u(cs * h / 2, 7),
      v(cs * h / 2, 7);
  rgbaToYuv420p(rgba.data(), rs, w, h, y.data(), ys, u.data(), cs, v.data(), cs);
  for (int r = 0; r < h; ++r) {
    for (int x = 0; x < ys; ++x) EXPECT_EQ(y[r * ys + x], x < w ? 235 : 7) << r << "," << x;
  }
  for (int r = 0; r < h / 2; ++r) {
    for (int x = 0; x < cs; ++x) {
      EXPECT_EQ(u[r * cs + x], x < w / 2 ? 128 : 7);
      EXPECT_EQ(v[r * cs + x], x < w / 2 ? 128 : 7);
    }
  }
}

}  // namespace
}  // namespace slungsim
