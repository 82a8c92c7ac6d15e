#pragma once
// RAII OSMesa context (GL 4.5 core, falling back to 3.3 core) rendering into client memory.
// OSMesa is told to store rows top-down (OSMESA_Y_UP = 0), so the only row flip happens inside
// Mesa's copy to the client buffer. readFrame() points that copy at the image itself (the client
// buffer is only where glFinish copies the frame to) and then back at the context's own buffer,
// so the frame is copied once and the image is not written after readFrame returns.

#include <cstdint>
#include <vector>

#include "render/RenderContext.hpp"

namespace slungsim {

class OsmesaContext final : public RenderContext {
 public:
  /// Throws std::runtime_error when no core context can be created.
  OsmesaContext(int width_px, int height_px);
  ~OsmesaContext() override;

  void makeCurrent() override;
  int width_px() const override { return width_; }
  int height_px() const override { return height_; }
  void readFrame(Image& out) override;
  unsigned framebuffer() const override { return 0; }
  std::string description() const override { return description_; }
  const char* backendName() const override { return "osmesa"; }

 private:
  void* context_ = nullptr;  // OSMesaContext (opaque; keeps GL/osmesa.h out of this header)
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::string description_;
};

}  // namespace slungsim
