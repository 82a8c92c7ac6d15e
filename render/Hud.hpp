#pragma once
// The text overlay, drawn into the default framebuffer after the scene: a panel with time,
// speed, altitude, α, wind speed; scenario, controller and camera names; distance labels on the
// ground's x axis every 5 m. Text is FreeType-rendered (FontAtlas) and drawn as one batch of
// textured quads. Requires a current GL 3.3+ core context that outlives this object.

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
  /// font_path empty = the DejaVuSans path configured at build time.
  Hud(int width_px, int height_px, const std::string& font_path = {});
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  void draw(const SimSample& sample, const SceneInfo& scene, const Camera& camera,
            std::string_view camera_name);
  /// The panel lines draw() shows for a sample (UTF-8), exposed for tests.
  static std::vector<std::string> panelLines(const SimSample& sample);
  static std::string defaultFontPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
