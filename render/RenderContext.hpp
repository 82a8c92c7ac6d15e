#pragma once
// A headless GL 3.3+ core context of a fixed size and the framebuffer to draw into. Two back
// ends implement it: EglContext (surfaceless EGL, EGL_PLATFORM_SURFACELESS_MESA, rendering into
// an FBO) and OsmesaContext (OSMesa, the default framebuffer in client memory; gone from Mesa
// 25.1). makeRenderContext() picks one: `auto` = EGL if a surfaceless display with a core context
// can be made, else OSMesa.

#include <memory>
#include <string>

#include "render/Image.hpp"

namespace slungsim {

class RenderContext {
 public:
  virtual ~RenderContext() = default;
  RenderContext() = default;
  RenderContext(const RenderContext&) = delete;
  RenderContext& operator=(const RenderContext&) = delete;

  virtual void makeCurrent() = 0;
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  /// GL name of the framebuffer everything is drawn into (0 = the default framebuffer).
  virtual unsigned framebuffer() const = 0;
  /// Finishes all GL work and copies the framebuffer into `out` (top row first).
  virtual void readFrame(Image& out) = 0;
  /// "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe ..."
  virtual std::string description() const = 0;
  /// "egl" | "osmesa"
  virtual const char* backendName() const = 0;
};

enum class GlBackend { Auto, Egl, Osmesa };

/// "auto" | "egl" | "osmesa"; throws std::invalid_argument naming `what` (e.g. "--gl" or
/// "SLUNGSIM_GL") and the value.
GlBackend parseGlBackend(const std::string& name, const std::string& what = "gl");
const char* glBackendName(GlBackend backend);

/// The context for `backend`. Auto tries EGL first and falls back to OSMesa; `fallback_reason`
/// (if given) receives why EGL was not used (empty when it was). Throws std::runtime_error when
/// the requested back end (or, for auto, neither) can make a core context.
std::unique_ptr<RenderContext> makeRenderContext(GlBackend backend, int width_px, int height_px,
                                                 std::string* fallback_reason = nullptr);

}  // namespace slungsim
