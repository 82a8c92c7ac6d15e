#include "render/FlightRecorder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "RenderTestUtil.hpp"
#include "render/PngReader.hpp"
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
  const std::string& no_egl = test::eglUnavailableReason();
  for (const std::string gl : {"osmesa", "auto", "egl"}) {
    if (gl == "egl" && !no_egl.empty()) continue;  // skipped below, after the rest is checked
    RenderConfig cfg = smallConfig();
    cfg.gl = gl;
    FlightRecorder rec(cfg, test::makeScene());
    rec.addSample(test::flightSample(0, cfg.fps));
    rec.finish();
    // auto is EGL where surfaceless Mesa works (this machine), else OSMesa saying why.
    const bool expect_egl = gl == "egl" || (gl == "auto" && no_egl.empty());
    EXPECT_STREQ(rec.backendName(), expect_egl ? "egl" : "osmesa")
        << gl << ": " << rec.fallbackReason();
    if (gl == "auto") {
      EXPECT_EQ(rec.fallbackReason(), no_egl);
    }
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
  if (!no_egl.empty()) GTEST_SKIP() << "osmesa and auto checked; no surfaceless EGL: " << no_egl;
}

/// The last of three frames of the test flight, rendered with `camera`, `antialias` and
/// `msaa_samples` (0 with antialias = FXAA), read back from its PNG.
Image lastFrame(const std::filesystem::path& dir, const std::string& camera, bool antialias,
                int msaa_samples) {
  RenderConfig cfg = smallConfig();
  cfg.camera = camera;
  cfg.antialias = antialias;
  cfg.msaa_samples = msaa_samples;
  cfg.frames_dir =
      (dir / (camera + "-" + std::to_string(antialias) + "-" + std::to_string(msaa_samples)))
          .string();
  FlightRecorder rec(cfg, test::makeScene());
  for (int k = 0; k < 3; ++k) rec.addSample(test::flightSample(k, cfg.fps));
  rec.finish();
  EXPECT_EQ(rec.framesRendered(), 3) << camera;
  EXPECT_EQ(rec.lastCamera().isOrthographic(), camera == "side-ortho") << camera;
  return readPng((std::filesystem::path(cfg.frames_dir) / "frame_000002.png").string());
}

TEST(FlightRecorderTest, EveryCameraAndMsaaRender) {
  test::TempDir dir("cameras");
  const int pixels = 320 * 180;
  std::vector<std::pair<std::string, Image>> msaa_frames;
  for (const std::string camera : {"chase", "side", "side-ortho", "fixed"}) {
    const Image msaa = lastFrame(dir.path, camera, true, 4);
    const Image aliased = lastFrame(dir.path, camera, false, 0);
    const Image fxaa = lastFrame(dir.path, camera, true, 0);
    // A frame with content: most pixels are not black (sky, ground, backdrop).
    const Image black{msaa.width_px, msaa.height_px, std::vector<std::uint8_t>(msaa.rgba.size())};
    EXPECT_GT(compareImages(msaa, black, 0).pixels_over_tolerance, pixels / 2) << camera;
    // MSAA is applied: it changes the frame, and only where it should, along the meshes' edges
    // (the ground, sky and ribbons are antialiased in their shaders either way, and the HUD is
    // drawn after the resolve): fewer than 2 % of the pixels (1152) more than 3 grey levels
    // apart (measured: 136 to 457, by camera). And it is not the FXAA pass (214 to 1494 apart).
    const ImageDifference d = compareImages(msaa, aliased, 3);
    EXPECT_GT(d.pixels_over_tolerance, 0) << camera << ": MSAA changed no pixel";
    EXPECT_LT(d.pixels_over_tolerance, pixels / 50) << camera << ": not the same view";
    EXPECT_GT(compareImages(msaa, fxaa, 3).pixels_over_tolerance, 0) << camera << ": FXAA's frame";
    msaa_frames.emplace_back(camera, msaa);
  }
  // Each camera is its own view: any two frames differ in more than a tenth of their pixels
  // (measured: 43 k to 57 k of 57.6 k).
  for (size_t i = 0; i < msaa_frames.size(); ++i) {
    for (size_t j = i + 1; j < msaa_frames.size(); ++j) {
      EXPECT_GT(
          compareImages(msaa_frames[i].second, msaa_frames[j].second, 3).pixels_over_tolerance,
          pixels / 10)
          << msaa_frames[i].first << " and " << msaa_frames[j].first;
    }
  }
}

}  // namespace
}  // namespace slungsim
