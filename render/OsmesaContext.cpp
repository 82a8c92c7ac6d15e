#include "render/OsmesaContext.hpp"

#include <stdexcept>
#include <string>

#include "render/GlHeaders.hpp"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

namespace slungsim {

namespace {
OSMesaContext createCore(int major, int minor) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         major,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         minor,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}
}  // namespace

OsmesaContext::OsmesaContext(int width_px, int height_px) : width_(width_px), height_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 8192 || height_px > 8192) {
    throw std::invalid_argument("OsmesaContext: width_px/height_px must be in 1..8192, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  OSMesaContext ctx = createCore(4, 5);
  if (!ctx) ctx = createCore(3, 3);
  if (!ctx) {
    throw std::runtime_error(
        "OsmesaContext: OSMesaCreateContextAttribs failed for GL 4.5 and 3.3 core profiles "
        "(is libosmesa6 built with gallium llvmpipe?)");
  }
  context_ = ctx;
  buffer_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4u, 0);
  try {
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(ctx);
    throw;
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // rows top-down in buffer_
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  description_ = std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::makeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw std::runtime_error("OsmesaContext: OSMesaMakeCurrent failed");
  }
}

void OsmesaContext::readFrame(Image& out) {
  out.resize(width_, height_);
  auto* ctx = static_cast<OSMesaContext>(context_);
  // The same context and size: Mesa keeps its framebuffer and only retargets the copy.
  if (!OSMesaMakeCurrent(ctx, out.rgba.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OsmesaContext: OSMesaMakeCurrent (readback) failed");
  }
  glFinish();     // OSMesa copies its colour buffer into out (flipping rows) here
  makeCurrent();  // later flushes copy into buffer_, never into the image handed on
}

}  // namespace slungsim
