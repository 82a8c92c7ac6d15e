#include "render/Hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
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

std::vector<std::string> Hud::legendLines(bool ghost) {
  std::vector<std::string> lines = {
      "trail (vehicle path)", "reference path", "x axis", "y axis",
      format("wind: arrow length ~ speed up to %.0f m/s", kWindArrowFullSpeed_m_s)};
  if (ghost) lines.emplace_back("ghost: reference position");
  return lines;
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

  /// Distance markers on the x axis (small font): every 5 m in view.
  void distanceLabels(const Camera& cam, double ground_z_m) {
    const Eigen::Vector3d e = cam.eye_W();
    const int x_lo = static_cast<int>(std::floor((e.x() - 60.0) / 5.0)) * 5;
    for (int x = x_lo; x <= x_lo + 120; x += 5) {
      const Eigen::Vector3d p(x, 0.0, ground_z_m);
      if ((p - e).norm() > 60.0) continue;
      const auto px = cam.project_px(p);
      if (!px || !onScreen(*px)) continue;
      const std::string label = std::to_string(x) + " m";
      const float w = static_cast<float>(small.textWidth_px(label));
      batch.text(small_id, label, static_cast<float>(px->x()) - 0.5f * w,
                 static_cast<float>(px->y()) - 4.0f, kDim);
    }
  }

  /// The wind speed beside the arrow's tip (the arrow saturates; the label does not).
  void windLabel(const SimSample& s, const SceneInfo& scene, const Camera& cam) {
    const WindArrow a = windArrow(s, scene);
    if (!a.visible) return;
    const auto px = cam.project_px(a.tip_W);
    const auto tail = cam.project_px(a.tail_W);
    if (!px || !onScreen(*px)) return;
    const std::string label = format(a.saturated ? "%.1f m/s (capped)" : "%.1f m/s", a.speed_m_s);
    const float w = static_cast<float>(small.textWidth_px(label)), lh = small.lineHeight_px();
    // Beyond the tip, on the side the arrow points to, so the label does not cover the arrow.
    const bool points_left = tail && tail->x() > px->x();
    const float x = static_cast<float>(px->x()) + (points_left ? -6.0f - w : 6.0f);
    const float y = static_cast<float>(px->y()) - 6.0f;
    batch.rect(small_id, x - 3, y - small.ascender_px() - 2, x + w + 3, y + 0.3f * lh, kPanel);
    batch.text(small_id, label, x, y, kWhite);
  }

  /// Bottom-left: a colour swatch and a name for each thing drawn in a colour.
  void legend(bool ghost) {
    const std::vector<std::string> lines = legendLines(ghost);
    const Eigen::Vector3f colours[] = {scene_colors::kTrail, scene_colors::kReference,
                                       scene_colors::kAxisX, scene_colors::kAxisY,
                                       scene_colors::kWind,  scene_colors::kGhost};
    const float lh = static_cast<float>(small.lineHeight_px()), pad = std::round(0.5f * lh);
    const float swatch = 1.6f * lh;
    int wmax = 0;
    for (const auto& l : lines) wmax = std::max(wmax, small.textWidth_px(l));
    const float y0 = height - pad - 2 * pad - lh * lines.size();
    batch.rect(small_id, pad, y0, pad + 3 * pad + swatch + wmax, height - pad, kPanel);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const float base = y0 + pad + small.ascender_px() + lh * i;
      const float mid = base - 0.35f * small.ascender_px();
      batch.rect(small_id, 2 * pad, mid - 2.0f, 2 * pad + swatch, mid + 2.0f, opaque(colours[i]));
      batch.text(small_id, lines[i], 3 * pad + swatch, base, kWhite);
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
    legend(ghost);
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
