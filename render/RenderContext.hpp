#pragma once
// A headless GL 3.3+ core context with a default framebuffer of a fixed size. OsmesaContext is
// the implementation today; an EGL (surfaceless / pbuffer) back end can implement the same
// interface later (OSMesa is gone from Mesa 25.1).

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
  /// Finishes all GL work and copies the default framebuffer into `out` (top row first).
  virtual void readFrame(Image& out) = 0;
  /// "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe ..."
  virtual std::string description() const = 0;
};

}  // namespace slungsim
