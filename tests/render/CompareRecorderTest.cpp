// render/CompareRecorder in-process: the shared bar's text (time, each run's α rounded to 0.1°,
// "(ended)" once a run's end is past) from hand-made samples, the frames written, and an
// unfinished comparison leaving no video behind.

#include "render/CompareRecorder.hpp"

#include <gtest/gtest.h>

#include "RenderTestUtil.hpp"
#include "render/VideoProbe.hpp"

namespace slungsim {
namespace {

/// A pane of samples at 0, 0.5, ... s with the given α (rad), one per frame at 2 fps, held at
/// the last for the frames after it.
ComparePane pane(const std::vector<double>& alpha_rad, std::int64_t frames) {
  ComparePane p;
  p.scene = test::makeScene();
  p.label = "pane";
  for (std::size_t i = 0; i < alpha_rad.size(); ++i) {
    p.samples.push_back(test::makeSample(0.5 * i, Eigen::Vector3d(0, 0, 2), alpha_rad[i]));
  }
  p.end_s = 0.5 * (alpha_rad.size() - 1);
  for (std::int64_t k = 0; k < frames; ++k) {
    p.sample_of_frame.push_back(std::min<std::int64_t>(k, alpha_rad.size() - 1));
  }
  return p;
}

RenderConfig smallConfig(const std::string& video_path) {
  RenderConfig c;
  c.width_px = 160;
  c.height_px = 120;
  c.fps = 2.0;
  c.video_path = video_path;
  return c;
}

TEST(CompareRecorderTest, BarShowsTheTimeAndEachRunsAlphaAndWhichEnded) {
  test::TempDir tmp("compare-bar");
  const std::string video = (tmp.path / "c.mp4").string();
  CompareRecorder rec(smallConfig(video), {pane({0.1, 0.0, 0.1}, 3), pane({-0.2, 0.05}, 3)});
  EXPECT_EQ(rec.frames(), 3);
  // 0.1 rad = 5.7296°, -0.2 rad = -11.459°, 0.05 rad = 2.8648°; an α that rounds to 0 is +0.0.
  EXPECT_EQ(rec.hudLine(0), "t 0.00 s   1 α +5.7°   2 α -11.5°");
  EXPECT_EQ(rec.hudLine(1), "t 0.50 s   1 α +0.0°   2 α +2.9°");
  EXPECT_EQ(rec.hudLine(2), "t 1.00 s   1 α +5.7°   2 α +2.9° (ended)");
  ASSERT_TRUE(rec.render());
  rec.finish();
  EXPECT_EQ(rec.framesWritten(), 3);
  const auto probe = VideoProbe::probe(video);
  EXPECT_EQ(probe.frames_decoded, 3);
  EXPECT_EQ(probe.width_px, 160);
  EXPECT_EQ(probe.height_px, 120);
}

TEST(CompareRecorderTest, UnfinishedComparisonLeavesNoVideo) {
  test::TempDir tmp("compare-unfinished");
  const std::string video = (tmp.path / "c.mp4").string();
  {
    CompareRecorder rec(smallConfig(video), {pane({0.1, 0.2}, 2), pane({0.0, 0.1}, 2)});
    ASSERT_TRUE(rec.render());
  }  // destroyed without finish(): as on an error
  EXPECT_FALSE(std::filesystem::exists(video));
  EXPECT_TRUE(test::temporariesIn(tmp.path).empty());
}

TEST(CompareRecorderTest, PanesWithoutSamplesForEveryFrameAreRefused) {
  ComparePane short_pane = pane({0.1}, 1);
  EXPECT_THROW(CompareRecorder(smallConfig(""), {pane({0.1, 0.2}, 2), short_pane}),
               std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
