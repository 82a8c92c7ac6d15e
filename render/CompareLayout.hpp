#pragma once
// `render --compare`'s geometry and time base, without GL (render/CompareRecorder.hpp draws).
//
// Space: 2 panes side by side, 3 or 4 in a 2 x 2 grid (the 4th cell of 3 stays empty), above a
// shared HUD bar across the bottom; each pane is a label strip above its view. The bar is 5 % of
// the height, a label strip 1/30 of it (both even, at least 16 px: 36 and 24 px at 720p);
// the columns split the width, the rows what the bar leaves, the left/top cell taking the
// smaller half of an odd split. A view smaller than 16 x 16 px is refused.
//
// Time: frame k shows t_k = k / fps, k = 0 .. K, K the first k with t_k >= the longest run's end
// (so every run's last state is shown); each run shows its row nearest t_k (a tie goes to the
// later row), and its last row once t_k is past its end: a shorter run is held at its last
// frame, and runs logged at different rates share one time base.

#include <cstdint>
#include <span>
#include <vector>

namespace slungsim {

struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;  ///< top-left corner and size [px], y down
  bool operator==(const PixelRect&) const = default;
};

struct CompareLayout {
  PixelRect hud_bar;
  std::vector<PixelRect> labels;  ///< one per pane
  std::vector<PixelRect> views;   ///< one per pane: what its FlightRecorder renders
};

/// The layout of `panes` (2..4) panes in a width_px x height_px frame. Throws
/// std::invalid_argument for another count or a view under 16 px.
CompareLayout compareLayout(int panes, int width_px, int height_px);

/// K + 1: the frames of a comparison whose longest run ends at end_s (>= 0), at fps (> 0).
std::int64_t compareFrameCount(double end_s, double fps);

/// For frame k = 0 .. frames - 1 the index of the row of `row_times_s` (increasing, not empty)
/// nearest k / fps, the last row past the end.
std::vector<std::int64_t> nearestRows(std::span<const double> row_times_s, double fps,
                                      std::int64_t frames);

}  // namespace slungsim
