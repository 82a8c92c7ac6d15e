#include "render/FlightRecorder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "RenderTestUtil.hpp"
#include "render/VideoProbe.hpp"

namespace slungsim {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

RenderConfig smallConfig() {
  RenderConfig cfg;
  cfg.width_px = 320;
  cfg.height_px = 180;
  cfg.fps = 30.0;
  return cfg;
}

TEST(FlightRecorderTest, SameInputGivesIdenticalPngBytes) {
  test::TempDir dir("png");
  for (const char* run : {"a", "b"}) {
    RenderConfig cfg = smallConfig();
    cfg.frames_dir = (dir.path / run).string();
    FlightRecorder rec(cfg, test::makeScene());
    for (int k = 0; k < 6; ++k) rec.addSample(test::flightSample(k, cfg.fps));
    rec.finish();
    EXPECT_EQ(rec.framesWritten(), 6);
  }
  for (int k = 0; k < 6; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    const std::string a = slurp(dir.path / "a" / name), b = slurp(dir.path / "b" / name);
    ASSERT_GT(a.size(), 1000u) << name;
    EXPECT_EQ(a.substr(1, 3), "PNG");
    EXPECT_TRUE(a == b) << name << " differs between identical runs";
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path / "a" / "frame_000006.png"));
}

TEST(FlightRecorderTest, Mp4DecodesToExpectedFramesAndSize) {
  test::TempDir dir("mp4");
  RenderConfig cfg = smallConfig();
  cfg.camera = "side";
  cfg.video_path = (dir.path / "flight.mp4").string();
  const int n = 45;
  {
    FlightRecorder rec(cfg, test::makeScene());
    for (int k = 0; k < n; ++k) rec.addSample(test::flightSample(k, cfg.fps));
    EXPECT_FALSE(std::filesystem::exists(cfg.video_path)) << "final name before finish()";
    rec.finish();
    EXPECT_EQ(rec.framesWritten(), n);
  }
  EXPECT_TRUE(test::temporariesIn(dir.path).empty());
  const VideoProbe probe = VideoProbe::probe(cfg.video_path);
  EXPECT_EQ(probe.frames_decoded, n);
  EXPECT_EQ(probe.width_px, 320);
  EXPECT_EQ(probe.height_px, 180);
  EXPECT_EQ(probe.codec_name, "h264");
  EXPECT_EQ(probe.pixel_format, "yuv420p");
  EXPECT_NEAR(probe.fps, 30.0, 1e-6);
  EXPECT_TRUE(probe.moov_before_mdat) << "faststart";
}

TEST(FlightRecorderTest, UnfinishedRecorderLeavesNoVideo) {
  test::TempDir dir("abort");
  RenderConfig cfg = smallConfig();
  cfg.video_path = (dir.path / "flight.mp4").string();
  {
    FlightRecorder rec(cfg, test::makeScene());
    for (int k = 0; k < 5; ++k) rec.addSample(test::flightSample(k, cfg.fps));
    // The temporary is this process's own (two renders into one folder must not share it).
    EXPECT_TRUE(std::filesystem::exists(cfg.video_path + ".tmp" + std::to_string(::getpid())));
  }
  EXPECT_FALSE(std::filesystem::exists(cfg.video_path));
  EXPECT_TRUE(test::temporariesIn(dir.path).empty());
}

TEST(FlightRecorderTest, RejectsBadConfig) {
  RenderConfig cfg = smallConfig();
  cfg.camera = "drone-cam";
  EXPECT_THROW(FlightRecorder(cfg, test::makeScene()), std::invalid_argument);
  cfg = smallConfig();
  cfg.width_px = 321;
  cfg.video_path = "/tmp/never.mp4";
  EXPECT_THROW(FlightRecorder(cfg, test::makeScene()), std::invalid_argument);
  cfg = smallConfig();
  cfg.fps = 0.0;
  EXPECT_THROW(FlightRecorder(cfg, test::makeScene()), std::invalid_argument);
  cfg = smallConfig();
  cfg.video_crf = 52;  // libx264 takes 0..51
  EXPECT_THROW(FlightRecorder(cfg, test::makeScene()), std::invalid_argument);
}

TEST(FlightRecorderTest, UsesTheRequestedGlBackEnd) {
  for (const char* gl : {"egl", "osmesa", "auto"}) {
    RenderConfig cfg = smallConfig();
    cfg.gl = gl;
    FlightRecorder rec(cfg, test::makeScene());
    rec.addSample(test::flightSample(0, cfg.fps));
    rec.finish();
    // auto is EGL on this machine (surfaceless Mesa); it says why if it fell back.
    EXPECT_STREQ(rec.backendName(), std::string(gl) == "osmesa" ? "osmesa" : "egl")
        << gl << ": " << rec.fallbackReason();
    EXPECT_NE(rec.contextDescription().find("Core Profile"), std::string::npos);
  }
  RenderConfig cfg = smallConfig();
  cfg.gl = "vulkan";
  try {
    FlightRecorder rec(cfg, test::makeScene());
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'vulkan'"), std::string::npos) << e.what();
  }
}

TEST(FlightRecorderTest, EveryCameraAndMsaaRender) {
  for (const char* camera : {"chase", "side", "side-ortho", "fixed"}) {
    RenderConfig cfg = smallConfig();
    cfg.camera = camera;
    cfg.msaa_samples = 4;
    FlightRecorder rec(cfg, test::makeScene());
    for (int k = 0; k < 3; ++k) rec.addSample(test::flightSample(k, cfg.fps));
    rec.finish();
    EXPECT_EQ(rec.framesRendered(), 3) << camera;
    EXPECT_EQ(rec.lastCamera().isOrthographic(), std::string(camera) == "side-ortho");
  }
}

}  // namespace
}  // namespace slungsim
