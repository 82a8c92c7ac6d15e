// The ground is drawn by programs built from render/shaders/plane.frag: without the contact-ring
// code (most frames: no body touches the ground) or with it (GROUND_RINGS), and with the shadow
// blobs (GROUND_SHADOWS) only inside their screen rectangle, the rest of the ground by the
// program without them. They are only faster: every frame must be pixel for pixel what the full
// shader draws over the whole ground (SceneRenderer::Options::ground_full_shader, the reference),
// rings on or off, the blobs' rectangle part of the view or all of it, perspective or side view
// with its backdrop plane, FXAA or none.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "RenderTestUtil.hpp"
#include "render/GroundPass.hpp"
#include "render/OsmesaContext.hpp"
#include "render/SceneRenderer.hpp"

namespace slungsim {
namespace {

constexpr int kW = 320, kH = 180;

Image render(const SceneInfo& scene, const SceneFrame& frame, const Camera& cam, Antialias aa,
             bool full_shader) {
  OsmesaContext ctx(kW, kH);
  SceneRenderer::Options opt;
  opt.width_px = kW;
  opt.height_px = kH;
  opt.antialias = aa;
  opt.ground_full_shader = full_shader;
  SceneRenderer renderer(opt, scene);
  renderer.render(frame, cam);
  Image img;
  ctx.readFrame(img);
  return img;
}

long differingPixels(const Image& a, const Image& b) {
  long n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) n += std::memcmp(a.pixel(x, y), b.pixel(x, y), 4) != 0;
  }
  return n;
}

TEST(GroundVariantTest, EveryFrameIsPixelExactlyTheFullGroundShaders) {
  SceneInfo grounded = test::makeScene();
  grounded.ground_enabled = true;
  grounded.ground_height_m = 0.5;
  grounded.vehicle_contact_radius_m = 0.05;  // the vehicle 5 cm above the plane: touching
  grounded.load_contact_radius_m = 0.02;     // the load 2 cm above: touching
  SceneInfo clear = grounded;
  clear.vehicle_contact_radius_m = 0.01;
  clear.load_contact_radius_m = 0.005;

  SceneFrame low;  // hovering just above the raised ground, the load beside it
  low.sample = test::makeSample(0.0, {0.0, 0.0, 0.55}, 0.0);
  low.sample.body.vehicles.front().p_attachment_W = {0.0, 0.0, 0.55};
  low.sample.body.p_mass_W = {0.9, 0.0, 0.52};
  const Camera oblique = Camera::perspective({0.45, -2.2, 1.9}, {0.45, 0.0, 0.5},
                                             Eigen::Vector3d::UnitZ(), 60.0, kW, kH);
  SceneFrame flying;  // the usual scene: 2 m up, a trail, the side view's backdrop
  flying.sample = test::flightSample(10, 30.0);
  const std::vector<Eigen::Vector3d> trail = {{3.0, 0.0, 2.0}, {2.8, 0.05, 2.02}, {2.6, 0.1, 2.03}};
  flying.trail_W = trail;
  flying.xz_backdrop = true;
  const Camera side = Camera::perspective({2.6, -4.0, 2.0}, {2.6, 0.0, 2.0},
                                          Eigen::Vector3d::UnitZ(), 60.0, kW, kH);
  SceneFrame chase = flying;  // towards the horizon, no backdrop: the fog and the blobs in view
  chase.xz_backdrop = false;
  const Camera towards_horizon = Camera::perspective({5.0, -1.5, 3.0}, {2.6, 0.0, 1.8},
                                                     Eigen::Vector3d::UnitZ(), 60.0, kW, kH);
  struct Case {
    const char* name;
    const SceneInfo* scene;
    const SceneFrame* frame;
    const Camera* cam;
  };
  const SceneInfo plain = test::makeScene();
  const Case cases[] = {{"rings on", &grounded, &low, &oblique},
                        {"rings off", &clear, &low, &oblique},
                        {"side view, backdrop", &plain, &flying, &side},
                        {"towards the horizon", &plain, &chase, &towards_horizon}};
  for (const Case& c : cases) {
    for (Antialias aa : {Antialias::None, Antialias::Fxaa}) {
      const Image fast = render(*c.scene, *c.frame, *c.cam, aa, false);
      const Image full = render(*c.scene, *c.frame, *c.cam, aa, true);
      EXPECT_EQ(differingPixels(fast, full), 0) << c.name << ", aa " << static_cast<int>(aa);
    }
  }
  // The cases do show rings where they touch (else "rings on" would prove nothing).
  EXPECT_GT(differingPixels(render(grounded, low, oblique, Antialias::None, false),
                            render(clear, low, oblique, Antialias::None, false)),
            100);
}

// At blobReach(w) radii the blob's factor in plane.frag, 1 - w exp(-2.5 d^2) in float, is exactly
// 1: w exp(-2.5 d^2) is below 2^-25 (half the spacing of the floats just below 1) with e^-1 to
// spare, for every strength the renderer uses (0.55 exp(-z / 6) and 0.45 exp(-z / 6)).
TEST(GroundVariantTest, BeyondTheBlobReachTheShadowFactorIsExactlyOne) {
  for (double w : {0.55, 0.45, 0.2, 1e-3}) {
    const double d = GroundPass::blobReach(w);
    EXPECT_LE(w * std::exp(-2.5 * d * d), std::ldexp(1.0, -25) * std::exp(-1.0) * (1 + 1e-12));
    for (double k : {1.0, 1.5, 4.0}) {  // and further out
      const float df = static_cast<float>(k * d);
      EXPECT_EQ(1.0f - static_cast<float>(w) * std::exp(-2.5f * df * df), 1.0f) << w << " " << k;
    }
  }
  EXPECT_NEAR(GroundPass::blobReach(0.55), 2.66, 0.01);  // the value the comments quote
}

}  // namespace
}  // namespace slungsim
