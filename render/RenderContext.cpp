#include "render/RenderContext.hpp"

#include <stdexcept>

#include "render/EglContext.hpp"
#include "render/OsmesaContext.hpp"

namespace slungsim {

GlBackend parseGlBackend(const std::string& name, const std::string& what) {
  if (name == "auto") return GlBackend::Auto;
  if (name == "egl") return GlBackend::Egl;
  if (name == "osmesa") return GlBackend::Osmesa;
  throw std::invalid_argument(what + ": expected one of auto | egl | osmesa, got '" + name + "'");
}

const char* glBackendName(GlBackend backend) {
  switch (backend) {
    case GlBackend::Auto:
      return "auto";
    case GlBackend::Egl:
      return "egl";
    case GlBackend::Osmesa:
      return "osmesa";
  }
  return "?";
}

std::unique_ptr<RenderContext> makeRenderContext(GlBackend backend, int width_px, int height_px,
                                                 std::string* fallback_reason) {
  if (fallback_reason) fallback_reason->clear();
  if (backend == GlBackend::Osmesa) return std::make_unique<OsmesaContext>(width_px, height_px);
  if (backend == GlBackend::Egl) return std::make_unique<EglContext>(width_px, height_px);
  try {
    return std::make_unique<EglContext>(width_px, height_px);
  } catch (const std::invalid_argument&) {
    throw;  // a bad size is not a reason to try another back end
  } catch (const std::exception& e) {
    if (fallback_reason) *fallback_reason = e.what();
  }
  return std::make_unique<OsmesaContext>(width_px, height_px);
}

}  // namespace slungsim
