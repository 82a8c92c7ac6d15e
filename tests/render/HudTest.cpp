#include "render/Hud.hpp"
#include "render/SceneParts.hpp"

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

TEST(HudTest, LegendListsOnlyWhatTheFrameDraws) {
  const Camera cam =
      Camera::perspective({0, -4, 3}, {0, 0, 1.5}, Eigen::Vector3d::UnitZ(), 60.0, 320, 180);
  SimSample windy = test::makeSample(1.0, {0, 0, 2}, 0.0);  // wind (-3, 1, 0) m/s
  SimSample calm = windy;
  calm.aero.vehicles.front().wind_W.setZero();
  const SceneInfo path = test::makeScene();  // a reference path from x = 3 to -2 m
  SceneInfo hover = path;
  hover.reference_path_W.assign(40, Eigen::Vector3d(0, 0, 2));  // one point: no path drawn
  auto text = [&](const SimSample& s, const SceneInfo& scene, bool ghost) {
    std::string all;
    for (const auto& l : Hud::legendLines(Hud::legendContent(s, scene, cam, ghost)))
      all += l + "\n";
    return all;
  };
  const std::string full = text(windy, path, true);
  for (const char* word : {"trail", "reference", "x axis", "y axis", "wind", "10 m/s", "ghost"}) {
    EXPECT_NE(full.find(word), std::string::npos) << word << " missing from\n" << full;
  }
  const std::string bare = text(calm, hover, false);
  for (const char* word : {"wind", "ghost", "reference"}) {
    EXPECT_EQ(bare.find(word), std::string::npos) << word << " listed but not drawn:\n" << bare;
  }
  EXPECT_NE(bare.find("trail"), std::string::npos) << bare;
  // The ground (z = 0) below a vehicle at 2 m is in view here: no drop line entry; seen from
  // close by, level, it is not, and the entry appears with the line.
  EXPECT_EQ(full.find("drop line"), std::string::npos) << full;
  const Camera level =
      Camera::perspective({0, -1.5, 2}, {0, 0, 2}, Eigen::Vector3d::UnitZ(), 40.0, 320, 180);
  EXPECT_TRUE(dropLine(windy, path, level).visible);
  const auto lines = Hud::legendLines(Hud::legendContent(windy, path, level, false));
  EXPECT_NE(lines.back().find("drop line"), std::string::npos) << lines.back();
}

TEST(HudTest, AxisDistanceLabelsNeverOverlap) {
  // GIVEN a low camera looking down the x axis (as the chase view of the 3 m cable did), where
  // the labels every 5 m crowd towards the horizon ("65 m70 m75 m")
  const Camera cam =
      Camera::perspective({-2, -4, 6}, {20, 0, 4}, Eigen::Vector3d::UnitZ(), 60.0, 1280, 720);
  auto width = [](const std::string& t) { return 9.0 * t.size(); };  // ~DejaVu at 16 px
  const double lh = 19.0;
  // (the precondition: placed naively, every 5 m in view, some of them do overlap)
  int naive = 0, naive_overlaps = 0;
  std::vector<Eigen::Vector2d> all;
  for (int x = -60; x <= 60; x += 5) {
    const Eigen::Vector3d p(x, 0, 0);
    const auto px = cam.project_px(p);
    if ((p - cam.eye_W()).norm() > 60.0 || !px || px->x() < 0 || px->x() > 1280 || px->y() < 0 ||
        px->y() > 720) {
      continue;
    }
    for (const auto& q : all) naive_overlaps += std::abs(q.x() - px->x()) < width("65 m");
    all.push_back(*px);
    ++naive;
  }
  ASSERT_GT(naive_overlaps, 0);
  // WHEN placed; THEN no two boxes (width x line height) overlap, and the near ones stay
  const auto labels = Hud::axisLabels(cam, 0.0, width, lh);
  ASSERT_GE(labels.size(), 4u);
  EXPECT_LT(static_cast<int>(labels.size()), naive);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      const auto& a = labels[i];
      const auto& b = labels[j];
      const bool overlap = std::abs(a.x_px - b.x_px) < 0.5 * (a.width_px + b.width_px) &&
                           std::abs(a.baseline_px - b.baseline_px) < lh;
      EXPECT_FALSE(overlap) << a.text << " and " << b.text;
    }
  }
  std::string kept;
  for (const auto& l : labels) kept += l.text + ", ";
  EXPECT_EQ(kept.rfind("10 m, 15 m, 20 m, 25 m, ", 0), 0u)
      << "the nearest labels are kept: " << kept;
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
