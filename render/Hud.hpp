#pragma once
// The text overlay, drawn into the target framebuffer after the scene: a panel with time, speed,
// altitude, α and β (degrees), wind speed and the active controller (and, for a chain or a cable,
// its kind and link count and the cable's tension or "slack"); scenario, controller and
// camera names; a legend naming what is drawn in the frame (the trail, the reference path when
// it is a path, the ground axes, the wind arrow's scale when there is wind, the ghost, the ground
// cue); the wind speed beside the wind arrow; the height beside the ground cue (the drop line,
// SceneParts.hpp) where it leaves the image; the ghost's direction and distance at the image's
// edge when it is off-screen; distance labels on the ground's x axis every 5 m, the nearest
// first and any that would overlap an already placed one dropped. Text is FreeType-rendered
// (FontAtlas) and drawn in batches (TextBatch). Requires a current GL 3.3+ core context that
// outlives this object.

#include <functional>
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
  /// What the legend lists: only what this frame draws.
  struct LegendContent {
    bool reference = true;   ///< the reference is a path (not a single point)
    bool wind = true;        ///< the wind arrow is drawn (wind above 0.05 m/s)
    bool ghost = false;      ///< --ghost
    bool drop_line = false;  ///< the ground cue is drawn
  };
  static LegendContent legendContent(const SimSample& sample, const SceneInfo& scene,
                                     const Camera& camera, bool ghost);
  /// The legend's entries (UTF-8), exposed for tests.
  static std::vector<std::string> legendLines(const LegendContent& content);

  /// A distance label on the ground's x axis: text centred on x_px, its baseline at
  /// baseline_px, width_px wide.
  struct AxisLabel {
    std::string text;
    double x_px = 0.0, baseline_px = 0.0, width_px = 0.0;
  };
  /// The labels every 5 m within 60 m of the eye that land in the image, nearest first, keeping
  /// only those whose box (width x line_height, with a gap of half a line height) overlaps no
  /// label already kept: the far ones, where perspective crowds them, thin out.
  static std::vector<AxisLabel> axisLabels(const Camera& camera, double ground_z_m,
                                           const std::function<double(const std::string&)>& width,
                                           double line_height_px);
  static std::string defaultFontPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
