#include "render/Hud.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"
#include "render/FontAtlas.hpp"
#include "render/OsmesaContext.hpp"

namespace slungsim {
namespace {

TEST(FontAtlasTest, RasterisesAsciiAndGreekWithFreeType) {
  const FontAtlas atlas(Hud::defaultFontPath(), 20);
  ASSERT_NE(atlas.glyph(U'A'), nullptr);
  ASSERT_NE(atlas.glyph(U'α'), nullptr);
  ASSERT_NE(atlas.glyph(U'°'), nullptr);
  EXPECT_GT(atlas.glyph(U'A')->w, 5);
  EXPECT_GT(atlas.textWidth_px("speed"), 30);
  EXPECT_EQ(FontAtlas::decodeUtf8("aα°"), std::u32string(U"aα°"));
  EXPECT_THROW(FontAtlas("/nonexistent/font.ttf", 20), std::runtime_error);
}

TEST(HudTest, PanelShowsAlphaAndBetaInDegreesWindAndController) {
  SimSample s = test::makeSample(12.345, {0, 0, 2.5}, 0.1);
  s.vehicles.front().beta_rad = -0.2;  // -11.459...°
  const auto lines = Hud::panelLines(s, test::makeScene());
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_NE(lines[0].find("12.35 s"), std::string::npos);
  EXPECT_NE(lines[2].find("2.50 m"), std::string::npos);
  EXPECT_NE(lines[3].find("α"), std::string::npos) << lines[3];
  EXPECT_NE(lines[3].find("+5.7°"), std::string::npos) << lines[3];
  EXPECT_NE(lines[4].find("β"), std::string::npos) << lines[4];
  EXPECT_NE(lines[4].find("-11.5°"), std::string::npos) << lines[4];
  EXPECT_NE(lines[5].find("3.2 m/s"), std::string::npos) << lines[5];  // |(-3, 1, 0)| = 3.16
  EXPECT_NE(lines[6].find("smc"), std::string::npos) << lines[6];      // the scene's controller
  // A negative zero (or -0.00001) is shown as +0.0, not as a flickering -0.0.
  s.vehicles.front().alpha_rad = -0.0;
  s.vehicles.front().beta_rad = -1e-5;
  const auto zero = Hud::panelLines(s, test::makeScene());
  EXPECT_NE(zero[3].find("+0.0°"), std::string::npos) << zero[3];
  EXPECT_NE(zero[4].find("+0.0°"), std::string::npos) << zero[4];
}

TEST(HudTest, LegendNamesTrailReferenceAxesWindScaleAndGhost) {
  const auto plain = Hud::legendLines(false);
  const auto with_ghost = Hud::legendLines(true);
  EXPECT_EQ(with_ghost.size(), plain.size() + 1);
  std::string all;
  for (const auto& l : with_ghost) all += l + "\n";
  for (const char* word : {"trail", "reference", "x axis", "y axis", "wind", "10 m/s", "ghost"}) {
    EXPECT_NE(all.find(word), std::string::npos) << word << " missing from\n" << all;
  }
}

TEST(HudTest, DrawsTextPixels) {
  OsmesaContext ctx(320, 180);
  Hud hud(320, 180);
  const Camera cam =
      Camera::perspective({0, -3, 1}, {0, 0, 1}, Eigen::Vector3d::UnitZ(), 60.0, 320, 180);
  // Clear to black through the GL context by drawing nothing but the HUD on a fresh buffer.
  hud.draw(test::makeSample(1.0, {0, 0, 1}, 0.0), test::makeScene(), cam, "side");
  Image img;
  ctx.readFrame(img);
  int bright = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 120; ++x) bright += img.pixel(x, y)[0] > 200;
  EXPECT_GT(bright, 50) << "no white text in the top-left panel";
}

}  // namespace
}  // namespace slungsim
