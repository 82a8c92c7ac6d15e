#pragma once
// Draws the 3-D scene into the current context's framebuffer (Options::target_framebuffer): sky
// (one full-screen pass), ground (one quad, procedural grid, distance fade and shadow blobs in the
// fragment shader; at the ground's height when it has one, with a white ring around the vehicle
// and the load where they touch it), the quadrotor (body, arms, hubs, turning blades,
// translucent rotor discs), rod (chain links, cable: render/PayloadShape.hpp), mass, trajectory
// trail, reference path, a wind arrow (saturating) and an optional ghost at the reference, with
// directional + hemispheric lighting and antialiasing: ground, backdrop and sky are antialiased in
// their shaders and the ribbons analytically, so FXAA filters only the screen rectangle of the
// meshes (copied with a blit and filtered back under a scissor: ~6 % of a 720p frame in the chase
// view); or MSAA resolved with a blit. The HUD is drawn on top by Hud. Requires a current GL 3.3+
// core context that outlives this object. GLSL sources: render/shaders/ (embedded at build time);
// mesh instances: render/SceneParts.hpp.

#include <Eigen/Core>
#include <memory>

#include "render/Camera.hpp"
#include "render/SceneFrame.hpp"
#include "render/SceneInfo.hpp"

namespace slungsim {

enum class Antialias { None, Fxaa, Msaa };

class SceneRenderer {
 public:
  struct Options {
    int width_px = 1280;
    int height_px = 720;
    Antialias antialias = Antialias::Fxaa;
    int msaa_samples = 4;  ///< used with Antialias::Msaa
    /// Draw the mass unlit in mass_marker_rgb (tests locate it by colour).
    bool mass_marker = false;
    Eigen::Vector3f mass_marker_rgb{1.0f, 0.0f, 1.0f};
    /// Draw the rod / chain links / cable unlit in link_marker_rgb (tests locate them by colour).
    bool link_marker = false;
    Eigen::Vector3f link_marker_rgb{0.0f, 1.0f, 1.0f};
    /// GL framebuffer to draw into: RenderContext::framebuffer() (0 = the default one).
    unsigned target_framebuffer = 0;
    /// The full ground shader (shadow blobs and contact rings) over the whole ground in every
    /// frame, instead of the rings only while one is on and the blobs only inside their screen
    /// rectangle (the frames are the same; this is the reference the tests compare with).
    bool ground_full_shader = false;
  };

  SceneRenderer(const Options& options, const SceneInfo& scene);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  void render(const SceneFrame& frame, const Camera& camera);
  /// Triangles submitted in the last render() (meshes + ribbons + ground/sky/post passes).
  long lastTriangleCount() const;
  /// Drawn radius of the mass [m].
  double massRadius_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
