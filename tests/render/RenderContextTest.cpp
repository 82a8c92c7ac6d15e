// The GL back ends behind RenderContext: surfaceless EGL (FBO) and OSMesa give frames in the
// same orientation and, for the same scene, the same pixels (both are llvmpipe here; tolerance
// 3 grey levels per channel, stated in case a driver rounds a blend differently).

#include "render/RenderContext.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"
#include "render/CameraRig.hpp"
#include "render/EglContext.hpp"
#include "render/GlHeaders.hpp"
#include "render/Hud.hpp"
#include "render/OsmesaContext.hpp"
#include "render/PngReader.hpp"
#include "render/SceneRenderer.hpp"

namespace slungsim {
namespace {

constexpr int kTolerance = 3;

TEST(RenderContextTest, SurfacelessEglGivesACoreContextAndAnFbo) {
  if (!test::eglUnavailableReason().empty()) {
    GTEST_SKIP() << "no surfaceless EGL here: " << test::eglUnavailableReason();
  }
  EglContext ctx(64, 32);
  EXPECT_NE(ctx.description().find("Core Profile"), std::string::npos) << ctx.description();
  EXPECT_NE(ctx.framebuffer(), 0u) << "no surface: it must render into an FBO";
  EXPECT_STREQ(ctx.backendName(), "egl");
  EXPECT_EQ(OsmesaContext(8, 8).framebuffer(), 0u);
  // Mesa's core profiles have GL_MESA_pack_invert: the readback is one copy, not read + flip
  // (BothBackEndsReadFramesTopRowFirst checks that its rows come out top first).
  if (ctx.description().find("Mesa") != std::string::npos) {
    EXPECT_TRUE(ctx.readsInOneCopy());
  }
}

/// Top half red, bottom half blue, cleared through GL (y is up in GL).
Image halves(RenderContext& ctx) {
  ctx.makeCurrent();
  const int w = ctx.width_px(), h = ctx.height_px();
  glBindFramebuffer(GL_FRAMEBUFFER, ctx.framebuffer());
  glViewport(0, 0, w, h);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, h / 2, w, h - h / 2);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  Image img;
  ctx.readFrame(img);
  return img;
}

TEST(RenderContextTest, BothBackEndsReadFramesTopRowFirst) {
  const bool egl = test::eglUnavailableReason().empty();
  for (GlBackend b : {GlBackend::Osmesa, GlBackend::Egl}) {
    if (b == GlBackend::Egl && !egl) {
      GTEST_SKIP() << "OSMesa checked; no surfaceless EGL here: " << test::eglUnavailableReason();
    }
    auto ctx = makeRenderContext(b, 40, 30);
    ASSERT_STREQ(ctx->backendName(), glBackendName(b));
    const Image img = halves(*ctx);
    ASSERT_EQ(img.width_px, 40);
    ASSERT_EQ(img.height_px, 30);
    EXPECT_EQ(img.pixel(5, 0)[0], 255) << glBackendName(b) << ": row 0 is not the top";
    EXPECT_EQ(img.pixel(5, 0)[2], 0) << glBackendName(b);
    EXPECT_EQ(img.pixel(5, 29)[2], 255) << glBackendName(b) << ": last row is not the bottom";
    EXPECT_EQ(img.pixel(5, 29)[0], 0) << glBackendName(b);
  }
}

Image renderScene(GlBackend backend, Antialias aa) {
  const int w = 320, h = 180;
  auto ctx = makeRenderContext(backend, w, h);
  SceneRenderer::Options opt;
  opt.width_px = w;
  opt.height_px = h;
  opt.antialias = aa;
  opt.target_framebuffer = ctx->framebuffer();
  const SceneInfo scene = test::makeScene();
  Image img;
  {
    SceneRenderer renderer(opt, scene);
    Hud hud(w, h, {}, ctx->framebuffer());
    RenderConfig cfg;
    cfg.width_px = w;
    cfg.height_px = h;
    CameraRig rig(cfg, scene);
    SceneFrame f;
    f.sample = test::flightSample(3, 30.0);
    f.ghost = true;
    const Camera cam = rig.update(f.sample);
    renderer.render(f, cam);
    hud.draw(f.sample, scene, cam, "chase", true);
    ctx->readFrame(img);
  }
  return img;
}

TEST(RenderContextTest, EglAndOsmesaRenderTheSameFrame) {
  if (!test::eglUnavailableReason().empty()) {
    GTEST_SKIP() << "no surfaceless EGL here: " << test::eglUnavailableReason();
  }
  for (Antialias aa : {Antialias::Fxaa, Antialias::Msaa, Antialias::None}) {
    const Image egl = renderScene(GlBackend::Egl, aa);
    const Image osmesa = renderScene(GlBackend::Osmesa, aa);
    const ImageDifference d = compareImages(egl, osmesa, kTolerance);
    EXPECT_EQ(d.pixels_over_tolerance, 0) << "max difference " << d.max_channel_diff;
    // Not trivially equal: the frame has content (sky, ground, text).
    const ImageDifference blank = compareImages(
        egl, Image{egl.width_px, egl.height_px, std::vector<std::uint8_t>(egl.rgba.size())}, 0);
    EXPECT_GT(blank.pixels_over_tolerance, egl.width_px * egl.height_px / 2);
  }
}

TEST(RenderContextTest, AutoPicksEglWhereItWorksElseOsmesaSayingWhy) {
  // Where surfaceless EGL works (this project's machine), auto is EGL and gives no reason;
  // elsewhere it is OSMesa and the reason is EGL's error.
  const std::string& no_egl = test::eglUnavailableReason();
  std::string why = "stale";
  auto ctx = makeRenderContext(GlBackend::Auto, 16, 16, &why);
  EXPECT_STREQ(ctx->backendName(), no_egl.empty() ? "egl" : "osmesa") << why;
  EXPECT_EQ(why, no_egl);
}

TEST(RenderContextTest, BadBackEndNamesAndSizesAreErrorsNamingTheValue) {
  EXPECT_EQ(parseGlBackend("osmesa"), GlBackend::Osmesa);
  try {
    parseGlBackend("vulkan", "SLUNGSIM_GL");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'vulkan'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("SLUNGSIM_GL"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EglContext(0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
