#pragma once
// RAII surfaceless EGL context (EGL_PLATFORM_SURFACELESS_MESA: no display server, no GPU needed;
// llvmpipe on this machine): GL 4.5 core, falling back to 3.3 core, rendering into an FBO (RGBA8
// colour + 24-bit depth renderbuffers) since there is no surface. readFrame() reads the FBO back
// with glReadPixels straight into the image, top row first exactly like OsmesaContext's: Mesa
// flips the rows as it copies them (GL_MESA_pack_invert, one copy per frame); without that
// extension it reads bottom row first into a buffer of its own and flips it (two copies).
//
// The gl* entry points the renderer calls are Mesa's (libOSMesa exports them, dispatching through
// the shared libglapi that libEGL_mesa also uses); the constructor checks that they reach this
// context (a non-Mesa EGL vendor would need libOpenGL instead) and throws otherwise.

#include <cstdint>
#include <vector>

#include "render/RenderContext.hpp"

namespace slungsim {

class EglContext final : public RenderContext {
 public:
  /// Throws std::invalid_argument for a bad size, std::runtime_error (naming the EGL call and
  /// error) when no surfaceless display or core context can be made.
  EglContext(int width_px, int height_px);
  ~EglContext() override;

  void makeCurrent() override;
  int width_px() const override { return width_; }
  int height_px() const override { return height_; }
  unsigned framebuffer() const override { return fbo_; }
  void readFrame(Image& out) override;
  std::string description() const override { return description_; }
  const char* backendName() const override { return "egl"; }
  /// Whether readFrame copies once (GL_MESA_pack_invert: Mesa flips the rows as it reads).
  bool readsInOneCopy() const { return pack_invert_; }

 private:
  void createFramebuffer();
  void release() noexcept;

  void* display_ = nullptr;  // EGLDisplay / EGLContext (opaque: keeps EGL/egl.h out of here)
  void* context_ = nullptr;
  int width_ = 0, height_ = 0;
  unsigned fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  bool pack_invert_ = false;        // GL_MESA_pack_invert: glReadPixels writes top row first
  std::vector<std::uint8_t> rows_;  // without it: the glReadPixels target, bottom row first
  std::string description_;
};

}  // namespace slungsim
