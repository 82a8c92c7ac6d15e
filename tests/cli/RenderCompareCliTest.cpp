// slungsim render --compare RUN_DIR... (render/CompareRecorder.hpp), end to end through the
// binary.
//
// Each pane is its run: the pane's pixels of every compare frame equal the frame `render --from`
// gives for that run at the pane's size and the same frame rate (the same samples through the
// same FlightRecorder on the same GL back end: the same bytes, so the tolerance is 0), and a run
// that ends sooner shows its last frame in the frames after it ended. The video has one frame per
// 1/fps of the longest run (VideoProbe decodes it).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli/CliTestSupport.hpp"
#include "render/PngReader.hpp"
#include "render/VideoProbe.hpp"

namespace {

namespace fs = std::filesystem;
using slungsim::Image;
using slungsim::testing::CliResult;
using slungsim::testing::frameName;
using slungsim::testing::runCli;
using slungsim::testing::shellQuoted;
using slungsim::testing::TempDir;

// 320 x 200: the bar is 16 px (200 * 0.05 = 10, at least 16), each label strip 16 px
// (render/CompareLayout.hpp), so each of the two views is 160 x 168 px at (0, 16) and (160, 16).
constexpr int kViewW = 160, kViewH = 168, kViewY = 16;

Image crop(const Image& img, int x0, int y0, int w, int h) {
  Image out;
  out.resize(w, h);
  for (int y = 0; y < h; ++y) {
    std::copy_n(img.pixel(x0, y0 + y), static_cast<std::size_t>(w) * 4,
                out.rgba.data() + static_cast<std::size_t>(y) * w * 4);
  }
  return out;
}

/// Two runs that look different: the paper's abrupt stop with and without α feedback, 1 s and
/// 0.6 s long (101 and 61 rows of the 100 Hz log).
struct TwoRuns {
  TempDir tmp{"render-compare"};
  fs::path a = tmp.path / "with", b = tmp.path / "without";
  TwoRuns() {
    const CliResult ra = runCli("run abrupt-stop --set duration_s=1 --out " + shellQuoted(a));
    EXPECT_EQ(ra.exit_code, 0) << ra.output;
    const CliResult rb =
        runCli("run abrupt-stop-no-feedback --set duration_s=0.6 --out " + shellQuoted(b));
    EXPECT_EQ(rb.exit_code, 0) << rb.output;
  }
};

TEST(RenderCompareCliTest, EachPaneIsItsRunsReplayAndTheShorterOneHoldsItsLastFrame) {
  const TwoRuns runs;
  const fs::path out = runs.tmp.path / "cmp";
  const CliResult c =
      runCli("render --compare " + shellQuoted(runs.a) + " " + shellQuoted(runs.b) + " --out " +
             shellQuoted(out) + " --width 320 --height 200 --fps 25 --frames");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // Labels: the scenarios differ, and so do the durations (an override each).
  EXPECT_NE(c.output.find("1: abrupt-stop, duration_s=1 ("), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("2: abrupt-stop-no-feedback, duration_s=0.6 ("), std::string::npos)
      << c.output;
  const fs::path ra = runs.tmp.path / "replay-a", rb = runs.tmp.path / "replay-b";
  const std::string size = " --width " + std::to_string(kViewW) + " --height " +
                           std::to_string(kViewH) + " --fps 25 --frames --no-video";
  ASSERT_EQ(
      runCli("render --from " + shellQuoted(runs.a) + " --out " + shellQuoted(ra) + size).exit_code,
      0);
  ASSERT_EQ(
      runCli("render --from " + shellQuoted(runs.b) + " --out " + shellQuoted(rb) + size).exit_code,
      0);
  // 1 s at 25 fps: 26 frames (t = 0 .. 1 s); the 0.6 s run has 16 (t = 0 .. 0.6 s).
  ASSERT_TRUE(fs::exists(out / "frames" / frameName(25)));
  EXPECT_FALSE(fs::exists(out / "frames" / frameName(26)));
  ASSERT_TRUE(fs::exists(rb / "frames" / frameName(15)));
  EXPECT_FALSE(fs::exists(rb / "frames" / frameName(16)));
  for (int k = 0; k <= 25; k += 3) {
    const Image frame = slungsim::readPng((out / "frames" / frameName(k)).string());
    ASSERT_EQ(frame.width_px, 320);
    ASSERT_EQ(frame.height_px, 200);
    const Image pane_a = crop(frame, 0, kViewY, kViewW, kViewH);
    const Image pane_b = crop(frame, kViewW, kViewY, kViewW, kViewH);
    const Image own_a = slungsim::readPng((ra / "frames" / frameName(k)).string());
    const Image own_b = slungsim::readPng((rb / "frames" / frameName(std::min(k, 15))).string());
    EXPECT_EQ(slungsim::compareImages(pane_a, own_a, 0).pixels_over_tolerance, 0) << "frame " << k;
    EXPECT_EQ(slungsim::compareImages(pane_b, own_b, 0).pixels_over_tolerance, 0) << "frame " << k;
    // ... and the two runs' pictures differ (else the check above could not tell them apart).
    EXPECT_GT(slungsim::compareImages(pane_a, pane_b, 8).pixels_over_tolerance, 100) << k;
  }
  // The shared bar changes with the time and the α it shows.
  const Image first = slungsim::readPng((out / "frames" / frameName(0)).string());
  const Image last = slungsim::readPng((out / "frames" / frameName(25)).string());
  EXPECT_GT(slungsim::compareImages(crop(first, 0, 184, 320, 16), crop(last, 0, 184, 320, 16), 8)
                .pixels_over_tolerance,
            0);
  const auto probe = slungsim::VideoProbe::probe((out / "compare.mp4").string());
  EXPECT_EQ(probe.frames_decoded, 26);
  EXPECT_DOUBLE_EQ(probe.fps, 25.0);
  EXPECT_EQ(probe.width_px, 320);
  EXPECT_EQ(probe.height_px, 200);
}

TEST(RenderCompareCliTest, BadInputIsRefusedBeforeAnythingIsWritten) {
  const TwoRuns runs;
  const std::string a = shellQuoted(runs.a), b = shellQuoted(runs.b);
  const fs::path out = runs.tmp.path / "never";
  const std::string to = " --out " + shellQuoted(out) + " --width 320 --height 200";
  auto refused = [&](const std::string& args, const std::string& message) {
    const CliResult r = runCli("render --compare " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  refused(a + to, "expected 2 to 4 run folders, got 1");
  refused(a + " " + b + " " + a + " " + b + " " + a + to, "expected 2 to 4 run folders, got 5");
  refused(a + " " + shellQuoted(runs.tmp.path / "gone") + to, "gone': no such folder");
  const fs::path summary_only = runs.tmp.path / "summary-only";
  fs::create_directories(summary_only);
  fs::copy_file(runs.a / "summary.json", summary_only / "summary.json");
  refused(a + " " + shellQuoted(summary_only) + to, "telemetry.csv: no such file");
  refused(a + " " + b + " --width 320 --height 200", "give --out DIR");
  refused(a + " " + b + to + " --camera nope", "--camera");
  refused(a + " " + b + " --out " + shellQuoted(out) + " --width 40 --height 40", "px per pane");
}

TEST(RenderCompareCliTest, RunsOfASweepArePanesLabelledByWhatTheySwept) {
  TempDir tmp("render-compare-sweep");
  const fs::path file = tmp.path / "k.yaml", sweep = tmp.path / "sweep";
  std::ofstream(file) << "base: abrupt-stop\nset:\n  duration_s: 0.3\n"
                         "grid:\n  controller.gains.k_alpha_m_s_rad: [0, 1]\n"
                         "outputs: [summary, telemetry]\n";
  const CliResult s = runCli("sweep " + shellQuoted(file) + " --out " + shellQuoted(sweep));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  std::vector<std::string> dirs;
  for (const auto& e : fs::directory_iterator(sweep / "runs")) dirs.push_back(e.path().string());
  ASSERT_EQ(dirs.size(), 2u);
  std::sort(dirs.begin(), dirs.end());
  const fs::path out = tmp.path / "cmp";
  const CliResult c =
      runCli("render --compare " + shellQuoted(dirs[0]) + " " + shellQuoted(dirs[1]) + " --out " +
             shellQuoted(out) + " --width 320 --height 200");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // Only the swept key labels a pane (duration_s is shared); which run is first is the ids'.
  EXPECT_NE(c.output.find(": controller.gains.k_alpha_m_s_rad=0 ("), std::string::npos) << c.output;
  EXPECT_NE(c.output.find(": controller.gains.k_alpha_m_s_rad=1 ("), std::string::npos) << c.output;
  // 0.3 s at the default 25 fps (the 100 Hz log's): 9 frames.
  EXPECT_EQ(slungsim::VideoProbe::probe((out / "compare.mp4").string()).frames_decoded, 9);
}

}  // namespace
