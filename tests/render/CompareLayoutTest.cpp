// render --compare's grid and time base (render/CompareLayout.hpp), no GL: rectangles computed by
// hand from the stated rules (bar 5 % of the height, label strip 1/30, both even and >= 16 px;
// columns and rows split in halves) and frame rows from t_k = k / fps.

#include "render/CompareLayout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using slungsim::compareFrameCount;
using slungsim::compareLayout;
using slungsim::nearestRows;
using slungsim::PixelRect;

TEST(CompareLayoutTest, TwoPanesSideBySideAboveTheBar) {
  const auto l = compareLayout(2, 1280, 720);
  EXPECT_EQ(l.hud_bar, (PixelRect{0, 684, 1280, 36}));  // 720 * 0.05 = 36
  ASSERT_EQ(l.views.size(), 2u);
  EXPECT_EQ(l.labels[0], (PixelRect{0, 0, 640, 24}));  // 720 / 30 = 24
  EXPECT_EQ(l.labels[1], (PixelRect{640, 0, 640, 24}));
  EXPECT_EQ(l.views[0], (PixelRect{0, 24, 640, 660}));  // 720 - 36 - 24
  EXPECT_EQ(l.views[1], (PixelRect{640, 24, 640, 660}));
}

TEST(CompareLayoutTest, ThreeAndFourPanesInATwoByTwoGrid) {
  const auto four = compareLayout(4, 1280, 720);
  ASSERT_EQ(four.views.size(), 4u);
  // rows of (720 - 36) / 2 = 342 px, each a 24 px label above a 318 px view
  EXPECT_EQ(four.views[0], (PixelRect{0, 24, 640, 318}));
  EXPECT_EQ(four.views[1], (PixelRect{640, 24, 640, 318}));
  EXPECT_EQ(four.labels[2], (PixelRect{0, 342, 640, 24}));
  EXPECT_EQ(four.views[2], (PixelRect{0, 366, 640, 318}));
  EXPECT_EQ(four.views[3], (PixelRect{640, 366, 640, 318}));
  const auto three = compareLayout(3, 1280, 720);
  ASSERT_EQ(three.views.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(three.views[i], four.views[i]);
}

TEST(CompareLayoutTest, CellsTileTheFrameWithoutOverlapOnOddSplits) {
  // 1002 x 501: columns 501 + 501; bar 2 round(25.05 / 2) = 26; strip 2 round(16.7 / 2) = 16;
  // rows of (501 - 26) = 475 = 237 + 238.
  const int w = 1002, h = 501;
  const auto l = compareLayout(4, w, h);
  EXPECT_EQ(l.hud_bar, (PixelRect{0, 475, 1002, 26}));
  EXPECT_EQ(l.views[3], (PixelRect{501, 237 + 16, 501, 238 - 16}));
  std::vector<int> covered(static_cast<std::size_t>(w * h), 0);
  auto add = [&](const PixelRect& r) {
    for (int y = r.y; y < r.y + r.h; ++y)
      for (int x = r.x; x < r.x + r.w; ++x) ++covered[static_cast<std::size_t>(y * w + x)];
  };
  add(l.hud_bar);
  for (const auto& r : l.labels) add(r);
  for (const auto& r : l.views) add(r);
  for (int c : covered) ASSERT_EQ(c, 1);
}

TEST(CompareLayoutTest, RefusesOneOrMoreThanFourRunsAndTinyPanes) {
  EXPECT_THROW(compareLayout(1, 1280, 720), std::invalid_argument);
  EXPECT_THROW(compareLayout(5, 1280, 720), std::invalid_argument);
  // 4 panes in 64 x 64: rows of (64 - 16) / 2 = 24 px less a 16 px label: 8 px views.
  EXPECT_THROW(compareLayout(4, 64, 64), std::invalid_argument);
  EXPECT_NO_THROW(compareLayout(2, 64, 64));  // 64 - 16 - 16 = 32 px
}

TEST(CompareLayoutTest, FramesReachTheLongestRunsEnd) {
  EXPECT_EQ(compareFrameCount(8.0, 25.0), 201);   // t = 0, 0.04, ..., 8
  EXPECT_EQ(compareFrameCount(8.01, 25.0), 202);  // the last frame, 8.04 s, is past the end
  EXPECT_EQ(compareFrameCount(6.5, 30.0), 196);   // 6.5 * 30 = 195 exactly
  EXPECT_EQ(compareFrameCount(0.0, 30.0), 1);
  EXPECT_EQ(compareFrameCount(0.1, 30.0), 4);  // 3 / 30 = 0.1 (the product 3.0000000000000004)
  EXPECT_THROW(compareFrameCount(1.0, 0.0), std::invalid_argument);
}

TEST(CompareLayoutTest, EachFrameTakesTheNearestRowAndHoldsTheLastOne) {
  // A 2 s run logged at 2 Hz shown for 4 s at 2 fps: rows 0..4, then the last one held.
  const std::vector<double> t = {0.0, 0.5, 1.0, 1.5, 2.0};
  EXPECT_EQ(nearestRows(t, 2.0, compareFrameCount(4.0, 2.0)),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 4, 4, 4, 4}));
  // A 100 Hz log at 30 fps: frame k at k / 30 s takes row round(10 k / 3).
  std::vector<double> t100;
  for (int j = 0; j <= 100; ++j) t100.push_back(j / 100.0);
  const auto rows = nearestRows(t100, 30.0, 31);
  for (int k = 0; k <= 30; ++k) EXPECT_EQ(rows[k], std::lround(10.0 * k / 3.0)) << k;
  // Halfway between two rows (exact in binary: 0.125 between 0 and 0.25): the later one.
  EXPECT_EQ(nearestRows(std::vector<double>{0.0, 0.25, 0.5}, 8.0, 2),
            (std::vector<std::int64_t>{0, 1}));
  // Rows that do not start at 0 s: the first row until the time reaches it.
  EXPECT_EQ(nearestRows(std::vector<double>{0.3, 0.6}, 10.0, 8),
            (std::vector<std::int64_t>{0, 0, 0, 0, 0, 1, 1, 1}));
}

}  // namespace
