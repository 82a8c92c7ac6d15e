#pragma once
// The text overlay, drawn into the target framebuffer after the scene: a panel with time, speed,
// altitude, α and β (degrees), wind speed and the active controller (and, for a chain or a cable,
// its kind and link count and the cable's tension or "slack"); scenario, controller and
// camera names; a legend naming the trail, the reference path, the ground axes, the wind arrow's
// scale (and the ghost when drawn); the wind speed beside the wind arrow; distance labels on the
// ground's x axis every 5 m. Text is FreeType-rendered (FontAtlas) and drawn in batches
// (TextBatch). Requires a current GL 3.3+ core context that outlives this object.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/SimSample.hpp"
#include "render/Camera.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

class Hud {
 public:
  /// font_path empty = the DejaVuSans path configured at build time; target_framebuffer =
  /// RenderContext::framebuffer().
  Hud(int width_px, int height_px, const std::string& font_path = {},
      unsigned target_framebuffer = 0);
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  void draw(const SimSample& sample, const SceneInfo& scene, const Camera& camera,
            std::string_view camera_name, bool ghost = false);
  /// The panel lines draw() shows for a sample (UTF-8), exposed for tests.
  static std::vector<std::string> panelLines(const SimSample& sample, const SceneInfo& scene);
  /// The panel's last lines for a chain or a cable (none for the rod): "chain ×6"; a cable's
  /// "tension 1.23 N", or "tension  slack" while slack (render/PayloadShape.hpp: cableSlack).
  static std::vector<std::string> payloadLines(const SimSample& sample, const SceneInfo& scene);
  /// The legend's entries (UTF-8), exposed for tests.
  static std::vector<std::string> legendLines(bool ghost);
  static std::string defaultFontPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
