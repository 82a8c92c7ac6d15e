#include "render/SceneRenderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "RenderTestUtil.hpp"
#include "render/CameraRig.hpp"
#include "render/OsmesaContext.hpp"

namespace slungsim {
namespace {

struct Centroid {
  double x = 0, y = 0;
  int count = 0;
};

Centroid magentaCentroid(const Image& img) {
  Centroid c;
  for (int y = 0; y < img.height_px; ++y) {
    for (int x = 0; x < img.width_px; ++x) {
      const auto* p = img.pixel(x, y);
      if (p[0] > 230 && p[1] < 25 && p[2] > 230) {
        c.x += x + 0.5;
        c.y += y + 0.5;
        ++c.count;
      }
    }
  }
  if (c.count) {
    c.x /= c.count;
    c.y /= c.count;
  }
  return c;
}

class SceneRendererTest : public ::testing::TestWithParam<std::string> {};

TEST(SceneRendererContextTest, HeadlessCoreContext) {
  OsmesaContext ctx(64, 32);
  EXPECT_NE(ctx.description().find("Core Profile"), std::string::npos) << ctx.description();
}

TEST_P(SceneRendererTest, MassAppearsAtProjectedPixel) {
  const int w = 320, h = 180;
  OsmesaContext ctx(w, h);
  SceneInfo scene = test::makeScene();
  scene.mass_radius_m = GetParam() == "fixed" ? 0.12 : 0.04;
  SceneRenderer::Options opt;
  opt.width_px = w;
  opt.height_px = h;
  opt.antialias = Antialias::None;
  opt.mass_marker = true;
  SceneRenderer renderer(opt, scene);
  RenderConfig cfg;
  cfg.width_px = w;
  cfg.height_px = h;
  cfg.camera = GetParam();
  CameraRig rig(cfg, scene);

  SceneFrame frame;
  frame.sample = test::makeSample(1.0, {1.0, 0.5, 2.0}, 0.35);
  const Camera cam = rig.update(frame.sample);
  renderer.render(frame, cam);
  Image img;
  ctx.readFrame(img);

  const auto expected = cam.project_px(frame.sample.body.p_mass_W);
  ASSERT_TRUE(expected);
  const Centroid c = magentaCentroid(img);
  ASSERT_GT(c.count, 4) << "mass not visible with camera " << GetParam();
  EXPECT_NEAR(c.x, expected->x(), 2.0);
  EXPECT_NEAR(c.y, expected->y(), 2.0);

  // Not blank: many distinct colours.
  std::set<std::uint32_t> colours;
  for (int i = 0; i < w * h; i += 7) {
    const auto* p = img.rgba.data() + 4 * i;
    colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  }
  EXPECT_GT(colours.size(), 8u);
  EXPECT_GT(renderer.lastTriangleCount(), 500);
  EXPECT_LT(renderer.lastTriangleCount(), 10000);
}

INSTANTIATE_TEST_SUITE_P(Cameras, SceneRendererTest,
                         ::testing::Values("chase", "side", "side-ortho", "fixed"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

TEST(SceneRendererAaTest, FxaaAndMsaaRenderTheMassToo) {
  const int w = 320, h = 180;
  OsmesaContext ctx(w, h);
  const SceneInfo scene = test::makeScene();
  for (Antialias aa : {Antialias::Fxaa, Antialias::Msaa}) {
    SceneRenderer::Options opt;
    opt.width_px = w;
    opt.height_px = h;
    opt.antialias = aa;
    opt.mass_marker = true;
    SceneRenderer renderer(opt, scene);
    SceneFrame frame;
    frame.sample = test::makeSample(0.0, {0.0, 0.0, 1.5}, -0.2);
    const Camera cam = Camera::perspective({0.0, -1.5, 1.3}, {0.0, 0.0, 1.3},
                                           Eigen::Vector3d::UnitZ(), 60.0, w, h);
    renderer.render(frame, cam);
    Image img;
    ctx.readFrame(img);
    const Centroid c = magentaCentroid(img);
    const auto expected = cam.project_px(frame.sample.body.p_mass_W);
    ASSERT_GT(c.count, 4);
    EXPECT_NEAR(c.x, expected->x(), 2.0);
    EXPECT_NEAR(c.y, expected->y(), 2.0);
  }
}

// FXAA filters only the rectangle around the meshes (ground, sky and ribbons antialias
// themselves): far from the vehicle the picture equals the unfiltered one, and the vehicle's
// edges are softened.
TEST(SceneRendererAaTest, FxaaTouchesOnlyTheVehicleRegion) {
  const int w = 320, h = 180;
  OsmesaContext ctx(w, h);
  const SceneInfo scene = test::makeScene();
  SceneFrame frame;
  frame.sample = test::makeSample(0.0, {0.0, 0.0, 1.5}, -0.2);
  const Camera cam =
      Camera::perspective({0.0, -1.5, 1.3}, {0.0, 0.0, 1.3}, Eigen::Vector3d::UnitZ(), 60.0, w, h);
  auto renderWith = [&](Antialias aa) {
    SceneRenderer::Options opt;
    opt.width_px = w;
    opt.height_px = h;
    opt.antialias = aa;
    SceneRenderer renderer(opt, scene);
    renderer.render(frame, cam);
    Image img;
    ctx.readFrame(img);
    return img;
  };
  const Image plain = renderWith(Antialias::None);
  const Image fxaa = renderWith(Antialias::Fxaa);
  const auto centre = cam.project_px(frame.sample.body.vehicles.front().p_W);
  ASSERT_TRUE(centre);
  const double reach_px = 0.6 * h;  // the vehicle spans well under this at 1.5 m
  int near_changed = 0, far_changed = 0, far_total = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool differs = std::memcmp(plain.pixel(x, y), fxaa.pixel(x, y), 3) != 0;
      if (std::hypot(x - centre->x(), y - centre->y()) < 0.25 * reach_px) {
        near_changed += differs;
      } else if (std::abs(x - centre->x()) > reach_px || std::abs(y - centre->y()) > reach_px) {
        far_changed += differs;
        ++far_total;
      }
    }
  }
  EXPECT_GT(near_changed, 20);
  ASSERT_GT(far_total, 1000);
  EXPECT_EQ(far_changed, 0);
}

}  // namespace
}  // namespace slungsim
