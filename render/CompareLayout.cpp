#include "render/CompareLayout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {

constexpr int kMinView_px = 16;

/// An even height of `fraction` of `total`, at least 16 px.
int strip(int total, double fraction) {
  return std::max(16, 2 * static_cast<int>(std::lround(total * fraction / 2.0)));
}

}  // namespace

CompareLayout compareLayout(int panes, int width_px, int height_px) {
  if (panes < 2 || panes > 4) {
    throw std::invalid_argument("render --compare: expected 2 to 4 run folders, got " +
                                std::to_string(panes));
  }
  CompareLayout layout;
  const int bar_h = strip(height_px, 0.05), label_h = strip(height_px, 1.0 / 30.0);
  layout.hud_bar = {0, height_px - bar_h, width_px, bar_h};
  const int rows = panes == 2 ? 1 : 2;
  const int col_w[2] = {width_px / 2, width_px - width_px / 2};
  const int grid_h = height_px - bar_h;
  const int row_h[2] = {rows == 1 ? grid_h : grid_h / 2, grid_h - grid_h / 2};
  for (int i = 0; i < panes; ++i) {
    const int col = i % 2, row = i / 2;
    const PixelRect cell{col == 0 ? 0 : col_w[0], row == 0 ? 0 : row_h[0], col_w[col], row_h[row]};
    layout.labels.push_back({cell.x, cell.y, cell.w, label_h});
    layout.views.push_back({cell.x, cell.y + label_h, cell.w, cell.h - label_h});
    if (layout.views.back().w < kMinView_px || layout.views.back().h < kMinView_px) {
      throw std::invalid_argument("render --compare: " + std::to_string(width_px) + "x" +
                                  std::to_string(height_px) + " px leaves " +
                                  std::to_string(layout.views.back().w) + "x" +
                                  std::to_string(layout.views.back().h) + " px per pane for " +
                                  std::to_string(panes) + " runs; give a larger --width/--height");
    }
  }
  return layout;
}

std::int64_t compareFrameCount(double end_s, double fps) {
  if (!(end_s >= 0.0) || !(fps > 0.0) || !std::isfinite(end_s * fps)) {
    throw std::invalid_argument("compareFrameCount: expected end_s >= 0 and fps > 0");
  }
  // k / fps >= end_s for k = ceil(end_s * fps); the product's rounding (a few ulp) must not add a
  // frame when end_s is on the grid (8 s at 25 fps: 200, not 201).
  const double k = end_s * fps;
  return static_cast<std::int64_t>(std::ceil(k - 1e-9 * std::max(1.0, k))) + 1;
}

std::vector<std::int64_t> nearestRows(std::span<const double> t, double fps, std::int64_t frames) {
  if (t.empty()) throw std::invalid_argument("nearestRows: no rows");
  std::vector<std::int64_t> rows;
  rows.reserve(static_cast<std::size_t>(std::max<std::int64_t>(frames, 0)));
  std::size_t j = 0;  // frame times increase: the first row at or after t_k only moves on
  for (std::int64_t k = 0; k < frames; ++k) {
    const double tk = static_cast<double>(k) / fps;
    while (j < t.size() && t[j] < tk) ++j;
    std::size_t pick = std::min(j, t.size() - 1);
    if (j > 0 && (j == t.size() || tk - t[j - 1] < t[j] - tk)) pick = j - 1;
    rows.push_back(static_cast<std::int64_t>(pick));
  }
  return rows;
}

}  // namespace slungsim
