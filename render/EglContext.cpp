#include "render/EglContext.hpp"

#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "render/GlHeaders.hpp"
// clang-format off
#include <EGL/egl.h>
#include <EGL/eglext.h>
// clang-format on

namespace slungsim {

namespace {

std::string eglError(const char* call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("EglContext: ") + call + " failed (EGL error " + code + ")";
}

// eglGetPlatformDisplayEXT returns one display per platform, shared by every EglContext. It is
// initialised once and never terminated: eglTerminate would end it under any other live context,
// and it unloads Mesa's driver, whose once-per-process allocations LeakSanitizer then reports
// from an "<unknown module>" it cannot attribute (or suppress). The process exit reclaims it.
std::mutex g_display_mutex;

EGLDisplay acquireDisplay() {
  const char* client_exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_exts || !std::strstr(client_exts, "EGL_MESA_platform_surfaceless")) {
    throw std::runtime_error(
        "EglContext: EGL_MESA_platform_surfaceless is not available (install libegl-mesa0 and "
        "libgl1-mesa-dri)");
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) throw std::runtime_error("EglContext: no eglGetPlatformDisplayEXT");
  std::lock_guard<std::mutex> lock(g_display_mutex);
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) throw std::runtime_error(eglError("eglGetPlatformDisplayEXT"));
  EGLint major = 0, minor = 0;  // a no-op on an initialised display
  if (!eglInitialize(display, &major, &minor)) {
    throw std::runtime_error(eglError("eglInitialize (surfaceless)"));
  }
  return display;
}

EGLContext createCore(EGLDisplay display, int major, int minor) {
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            major,
                            EGL_CONTEXT_MINOR_VERSION,
                            minor,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  return eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
}

/// Whether the current context lists `name` (core profiles list extensions one by one).
bool hasGlExtension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
    if (e && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

}  // namespace

EglContext::EglContext(int width_px, int height_px) : width_(width_px), height_(height_px) {
  if (width_px <= 0 || height_px <= 0 || width_px > 8192 || height_px > 8192) {
    throw std::invalid_argument("EglContext: width_px/height_px must be in 1..8192, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  EGLDisplay display = acquireDisplay();
  display_ = display;
  try {
    const char* exts = eglQueryString(display, EGL_EXTENSIONS);
    if (!exts || !std::strstr(exts, "EGL_KHR_no_config_context") ||
        !std::strstr(exts, "EGL_KHR_surfaceless_context")) {
      throw std::runtime_error(
          "EglContext: the surfaceless display lacks EGL_KHR_no_config_context or "
          "EGL_KHR_surfaceless_context");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglError("eglBindAPI(OpenGL)"));
    EGLContext ctx = createCore(display, 4, 5);
    if (ctx == EGL_NO_CONTEXT) ctx = createCore(display, 3, 3);
    if (ctx == EGL_NO_CONTEXT)
      throw std::runtime_error(eglError("eglCreateContext (core 4.5/3.3)"));
    context_ = ctx;
    makeCurrent();
    // The linked gl* entry points must reach this context (see the header).
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!version || !std::strstr(version, "Core Profile")) {
      throw std::runtime_error(
          "EglContext: the GL entry points do not reach the EGL context (not a Mesa EGL "
          "vendor?)");
    }
    description_ = std::string(version) + " / " + (renderer ? renderer : "?");
    pack_invert_ = hasGlExtension("GL_MESA_pack_invert");
    createFramebuffer();
  } catch (...) {
    release();
    throw;
  }
}

void EglContext::createFramebuffer() {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_rb_);
  glGenRenderbuffers(1, &depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("EglContext: framebuffer incomplete (status 0x" +
                             std::to_string(status) + ")");
  }
  // Like a fresh default framebuffer: cleared, bound.
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!pack_invert_) {
    rows_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4u, 0);
  }
}

void EglContext::release() noexcept {
  auto* display = static_cast<EGLDisplay>(display_);
  if (!display) return;
  if (context_) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_));
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_rb_) glDeleteRenderbuffers(1, &color_rb_);
    if (depth_rb_) glDeleteRenderbuffers(1, &depth_rb_);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, static_cast<EGLContext>(context_));
  }
  context_ = nullptr;
  fbo_ = color_rb_ = depth_rb_ = 0;
  display_ = nullptr;
}

EglContext::~EglContext() {
  release();
}

void EglContext::makeCurrent() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_))) {
    throw std::runtime_error(eglError("eglMakeCurrent"));
  }
  if (fbo_) glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

void EglContext::readFrame(Image& out) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  out.resize(width_, height_);
  if (pack_invert_) {  // Mesa writes the rows top first: the one copy
    glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
    return;
  }
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows_.data());
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4u;
  for (int y = 0; y < height_; ++y) {  // GL rows are bottom-up: the one flip
    std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * row_bytes,
                rows_.data() + static_cast<std::size_t>(height_ - 1 - y) * row_bytes, row_bytes);
  }
}

}  // namespace slungsim
