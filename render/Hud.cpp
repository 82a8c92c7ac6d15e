#include "render/Hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include "render/FontAtlas.hpp"
#include "render/PayloadShape.hpp"
#include "render/SceneColors.hpp"
#include "render/SceneParts.hpp"
#include "render/TextBatch.hpp"

namespace slungsim {

namespace {

std::string format(const char* fmt, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

/// Degrees to one decimal with a sign, "+0.0" for anything that rounds to zero (never "-0.0").
double tenthsDeg(double rad) {
  const double tenths = std::round(rad * 1800.0 / std::numbers::pi);
  return tenths == 0.0 ? 0.0 : tenths / 10.0;
}

Eigen::Vector4f opaque(const Eigen::Vector3f& c) {
  return {c.x(), c.y(), c.z(), 1.0f};
}

const Eigen::Vector4f kWhite(1.0f, 1.0f, 1.0f, 1.0f);
const Eigen::Vector4f kPanel(0.05f, 0.07f, 0.10f, 0.55f);
const Eigen::Vector4f kDim(0.10f, 0.12f, 0.16f, 0.95f);

}  // namespace

std::string Hud::defaultFontPath() {
  return SLUNGSIM_HUD_FONT;
}

std::vector<std::string> Hud::panelLines(const SimSample& s, const SceneInfo& scene) {
  std::vector<std::string> lines = {
      format("t       %.2f s", s.t_s),
      format("speed  %.2f m/s", s.body.vehicles.front().v_W.norm()),
      format("alt      %.2f m", s.body.vehicles.front().p_W.z()),
      format("α        %+.1f°", tenthsDeg(s.vehicles.front().alpha_rad)),
      format("β        %+.1f°", tenthsDeg(s.vehicles.front().beta_rad)),
      format("wind   %.1f m/s", s.aero.vehicles.front().wind_W.norm()),
      "ctrl    " + (scene.controller_name.empty() ? std::string("?") : scene.controller_name)};
  const std::vector<std::string> load = payloadLines(s, scene);
  lines.insert(lines.end(), load.begin(), load.end());
  return lines;
}

std::vector<std::string> Hud::payloadLines(const SimSample& s, const SceneInfo& scene) {
  if (scene.payload_kind == PayloadKind::Rod) return {};  // the paper's rod: as it always was
  std::vector<std::string> lines = {std::string(payloadKindName(scene.payload_kind)) + " x" +
                                    std::to_string(std::max(scene.payload_links, 1))};
  if (scene.payload_kind == PayloadKind::Cable) {
    lines.push_back(cableSlack(s, scene)
                        ? std::string("tension  slack")
                        : format("tension %.2f N", s.vehicles.front().line_tension_N));
  }
  return lines;
}

namespace {
struct LegendEntry {
  std::string text;
  Eigen::Vector3f rgb;
};

std::vector<LegendEntry> legendEntries(const Hud::LegendContent& c) {
  std::vector<LegendEntry> out = {{"trail (vehicle path)", scene_colors::kTrail}};
  if (c.reference) out.push_back({"reference path", scene_colors::kReference});
  out.push_back({"x axis", scene_colors::kAxisX});
  out.push_back({"y axis", scene_colors::kAxisY});
  if (c.wind) {
    out.push_back({format("wind: arrow length ~ speed up to %.0f m/s", kWindArrowFullSpeed_m_s),
                   scene_colors::kWind});
  }
  if (c.ghost) out.push_back({"ghost: reference position", scene_colors::kGhost});
  if (c.drop_line) out.push_back({"drop line: height above ground", scene_colors::kDropLine});
  return out;
}
}  // namespace

Hud::LegendContent Hud::legendContent(const SimSample& s, const SceneInfo& scene,
                                      const Camera& camera, bool ghost) {
  LegendContent c;
  c.reference = referencePathDrawn(scene);
  c.wind = windArrow(s, scene).visible;
  c.ghost = ghost && s.vehicles.front().reference.p_W.allFinite();
  c.drop_line = dropLine(s, scene, camera).visible;
  return c;
}

std::vector<std::string> Hud::legendLines(const LegendContent& content) {
  std::vector<std::string> lines;
  for (const LegendEntry& e : legendEntries(content)) lines.push_back(e.text);
  return lines;
}

std::vector<Hud::AxisLabel> Hud::axisLabels(const Camera& cam, double ground_z_m,
                                            const std::function<double(const std::string&)>& width,
                                            double line_height_px) {
  const Eigen::Vector3d e = cam.eye_W();
  struct Candidate {
    double distance_m;
    AxisLabel label;
  };
  std::vector<Candidate> candidates;
  const int x_lo = static_cast<int>(std::floor((e.x() - 60.0) / 5.0)) * 5;
  for (int x = x_lo; x <= x_lo + 120; x += 5) {
    const Eigen::Vector3d p(x, 0.0, ground_z_m);
    const double dist = (p - e).norm();
    if (dist > 60.0) continue;
    const auto px = cam.project_px(p);
    if (!px || px->x() < 0 || px->x() > cam.width_px() || px->y() < 0 ||
        px->y() > cam.height_px()) {
      continue;
    }
    AxisLabel l;
    l.text = std::to_string(x) + " m";
    l.width_px = width(l.text);
    l.x_px = px->x();
    l.baseline_px = px->y() - 4.0;
    candidates.push_back({dist, l});
  }
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.distance_m < b.distance_m; });
  const double gap = 0.5 * line_height_px;
  std::vector<AxisLabel> kept;
  for (const Candidate& c : candidates) {
    const AxisLabel& l = c.label;
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const AxisLabel& k) {
      return std::abs(l.x_px - k.x_px) < 0.5 * (l.width_px + k.width_px) + gap &&
             std::abs(l.baseline_px - k.baseline_px) < line_height_px + gap;
    });
    if (!overlaps) kept.push_back(l);
  }
  return kept;
}

struct Hud::Impl {
  int width, height;
  unsigned framebuffer;
  FontAtlas font, small;
  TextBatch batch;
  int big_id, small_id;

  Impl(int w, int h, const std::string& path, unsigned fb)
      : width(w),
        height(h),
        framebuffer(fb),
        font(path, std::clamp(h / 30, 9, 64)),
        small(path, std::clamp(h / 44, 8, 48)),
        big_id(batch.addFont(font)),
        small_id(batch.addFont(small)) {}

  bool onScreen(const Eigen::Vector2d& px) const {
    return px.x() >= 0 && px.x() <= width && px.y() >= 0 && px.y() <= height;
  }

  /// Distance markers on the x axis (small font): every 5 m in view, none overlapping.
  void distanceLabels(const Camera& cam, double ground_z_m) {
    const auto labels = axisLabels(
        cam, ground_z_m, [this](const std::string& t) { return small.textWidth_px(t); },
        small.lineHeight_px());
    for (const AxisLabel& l : labels) {
      batch.text(small_id, l.text, static_cast<float>(l.x_px - 0.5 * l.width_px),
                 static_cast<float>(l.baseline_px), kDim);
    }
  }

  /// A label on a dark box, its baseline's left end at (x, y).
  void boxedLabel(const std::string& label, float x, float y) {
    const float w = static_cast<float>(small.textWidth_px(label)), lh = small.lineHeight_px();
    batch.rect(small_id, x - 3, y - small.ascender_px() - 2, x + w + 3, y + 0.3f * lh, kPanel);
    batch.text(small_id, label, x, y, kWhite);
  }

  /// The ground cue's height where the drop line leaves the image (its lowest visible point).
  void dropLineLabel(const SimSample& s, const SceneInfo& scene, const Camera& cam) {
    const DropLine d = dropLine(s, scene, cam);
    if (!d.visible) return;
    std::optional<Eigen::Vector2d> lowest;
    for (int i = 0; i <= 64; ++i) {  // walk down the line to the last point in the image
      const auto px = cam.project_px(d.top_W + (i / 64.0) * (d.foot_W - d.top_W));
      if (px && onScreen(*px)) lowest = px;
    }
    if (!lowest) return;
    const std::string label = format("%.2f m above ground", d.height_m);
    const float w = static_cast<float>(small.textWidth_px(label));
    const float x = std::clamp(static_cast<float>(lowest->x()) + 8.0f, 4.0f, width - w - 8.0f);
    const float y =
        std::min(static_cast<float>(lowest->y()), height - 0.6f * small.lineHeight_px());
    boxedLabel(label, x, y);
  }

  /// The ghost labelled with its distance from the vehicle: beside it when in view (far away it
  /// is small), at the image edge in its direction when not.
  void ghostMarker(const SimSample& s, const Camera& cam) {
    const Eigen::Vector3d& p = s.vehicles.front().reference.p_W;
    if (!p.allFinite()) return;
    const double dist = (p - s.body.vehicles.front().p_W).norm();
    const auto px = cam.project_px(p);
    if (px && onScreen(*px)) {
      boxedLabel(format("ghost %.1f m", dist), static_cast<float>(px->x()) + 10.0f,
                 static_cast<float>(px->y()) - 10.0f);
      return;
    }
    // The direction on the image plane, from the view-space position (flipped when behind).
    const Eigen::Vector4d v = cam.view() * p.homogeneous();
    Eigen::Vector2d dir(v.x(), -v.y());
    if (v.z() > 0.0 && !cam.isOrthographic()) dir = -dir;
    if (!(dir.norm() > 1e-9)) dir = Eigen::Vector2d(0.0, 1.0);
    dir.normalize();
    const Eigen::Vector2d centre(0.5 * width, 0.5 * height);
    const double margin = 0.08 * height;
    const double hx = 0.5 * width - 2.5 * margin, hy = 0.5 * height - margin;
    const double scale = std::min(std::abs(dir.x()) > 1e-9 ? hx / std::abs(dir.x()) : 1e9,
                                  std::abs(dir.y()) > 1e-9 ? hy / std::abs(dir.y()) : 1e9);
    const Eigen::Vector2d at = centre + scale * dir;
    const std::string text = format("ghost %.1f m", dist);
    // An ASCII arrow along the larger screen component (the atlas has no arrow glyphs).
    const bool across = std::abs(dir.x()) >= std::abs(dir.y());
    const std::string label = across ? (dir.x() < 0 ? "<- " + text : text + " ->")
                                     : (dir.y() < 0 ? "^ " + text : "v " + text);
    const float w = static_cast<float>(small.textWidth_px(label));
    const float x = static_cast<float>(at.x()) - 0.5f * w, y = static_cast<float>(at.y());
    batch.rect(small_id, x - 9, y - small.ascender_px() - 2, x - 4, y + 2,
               opaque(scene_colors::kGhost));
    boxedLabel(label, x, y);
  }

  /// The wind speed beside the arrow's tip (the arrow saturates; the label does not).
  void windLabel(const SimSample& s, const SceneInfo& scene, const Camera& cam) {
    const WindArrow a = windArrow(s, scene);
    if (!a.visible) return;
    const auto px = cam.project_px(a.tip_W);
    const auto tail = cam.project_px(a.tail_W);
    if (!px || !onScreen(*px)) return;
    const std::string label = format(a.saturated ? "%.1f m/s (capped)" : "%.1f m/s", a.speed_m_s);
    const float w = static_cast<float>(small.textWidth_px(label));
    // Beyond the tip, on the side the arrow points to, so the label does not cover the arrow.
    const bool points_left = tail && tail->x() > px->x();
    const float x = static_cast<float>(px->x()) + (points_left ? -6.0f - w : 6.0f);
    const float y = static_cast<float>(px->y()) - 6.0f;
    boxedLabel(label, x, y);
  }

  /// Bottom-left: a colour swatch and a name for each thing drawn in a colour.
  void legend(const LegendContent& content) {
    const std::vector<LegendEntry> entries = legendEntries(content);
    const float lh = static_cast<float>(small.lineHeight_px()), pad = std::round(0.5f * lh);
    const float swatch = 1.6f * lh;
    int wmax = 0;
    for (const auto& e : entries) wmax = std::max(wmax, small.textWidth_px(e.text));
    const float y0 = height - pad - 2 * pad - lh * entries.size();
    batch.rect(small_id, pad, y0, pad + 3 * pad + swatch + wmax, height - pad, kPanel);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const float base = y0 + pad + small.ascender_px() + lh * i;
      const float mid = base - 0.35f * small.ascender_px();
      batch.rect(small_id, 2 * pad, mid - 2.0f, 2 * pad + swatch, mid + 2.0f,
                 opaque(entries[i].rgb));
      batch.text(small_id, entries[i].text, 3 * pad + swatch, base, kWhite);
    }
  }

  void panel(const SimSample& s, const SceneInfo& scene) {
    const float pad = std::round(0.4f * font.lineHeight_px());
    const float lh = static_cast<float>(font.lineHeight_px());
    const auto lines = panelLines(s, scene);
    int wmax = 0;
    for (const auto& l : lines) wmax = std::max(wmax, font.textWidth_px(l));
    batch.rect(big_id, pad, pad, pad + 2 * pad + wmax,
               pad + 2 * pad + lh * lines.size() - 0.2f * lh, kPanel);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      batch.text(big_id, lines[i], 2 * pad, 2 * pad + font.ascender_px() + lh * i - 0.1f * lh,
                 kWhite);
    }
  }

  /// Names, top-right.
  void names(const SceneInfo& scene, std::string_view camera_name) {
    const float pad = std::round(0.4f * font.lineHeight_px());
    const float lh = static_cast<float>(font.lineHeight_px());
    const std::string title = scene.scenario_name.empty() ? "slungsim" : scene.scenario_name;
    const std::string sub =
        (scene.controller_name.empty() ? std::string("controller ?") : scene.controller_name) +
        " · " + std::string(camera_name) + " camera";
    const float tw = static_cast<float>(std::max(font.textWidth_px(title), font.textWidth_px(sub)));
    const float x0 = width - pad - 2 * pad - tw;
    batch.rect(big_id, x0, pad, width - pad, pad + 2 * pad + 2 * lh - 0.2f * lh, kPanel);
    batch.text(big_id, title, x0 + pad, 2 * pad + font.ascender_px() - 0.1f * lh, kWhite);
    batch.text(big_id, sub, x0 + pad, 2 * pad + font.ascender_px() + 0.9f * lh, kWhite);
  }

  void draw(const SimSample& s, const SceneInfo& scene, const Camera& cam,
            std::string_view camera_name, bool ghost) {
    batch.begin(framebuffer, width, height);
    distanceLabels(cam, scene.groundZ_m());
    windLabel(s, scene, cam);
    dropLineLabel(s, scene, cam);
    if (ghost) ghostMarker(s, cam);
    legend(legendContent(s, scene, cam, ghost));
    batch.flush(small_id);
    panel(s, scene);
    names(scene, camera_name);
    batch.flush(big_id);
    batch.end();
  }
};

Hud::Hud(int width_px, int height_px, const std::string& font_path, unsigned target_framebuffer)
    : impl_(std::make_unique<Impl>(width_px, height_px,
                                   font_path.empty() ? defaultFontPath() : font_path,
                                   target_framebuffer)) {}
Hud::~Hud() = default;
void Hud::draw(const SimSample& sample, const SceneInfo& scene, const Camera& camera,
               std::string_view camera_name, bool ghost) {
  impl_->draw(sample, scene, camera, camera_name, ghost);
}

}  // namespace slungsim
