// slungsim render --from RUN_DIR (a run rendered from its telemetry alone) and the GL back end
// choice (--gl, SLUNGSIM_GL), end to end through the binary.
//
// Replay = live: a run rendered live with one frame per log row (--fps = log rate) and the same
// run replayed give the same frames within kTolerance grey levels per channel and pixel (the
// replay rebuilds the attitude from the logged roll/pitch/yaw, so the last bits of the pose
// differ; everything else is the same data through the same FlightRecorder).

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/CliTestSupport.hpp"
#include "render/PngReader.hpp"
#include "render/RenderTestUtil.hpp"
#include "render/VideoProbe.hpp"

namespace {

namespace fs = std::filesystem;
using slungsim::testing::CliResult;
using slungsim::testing::fileSize;
using slungsim::testing::frameName;
using slungsim::testing::readFile;
using slungsim::testing::runCli;
using slungsim::testing::runShell;
using slungsim::testing::shellQuoted;
using slungsim::testing::spawnCli;
using slungsim::testing::TempDir;
using slungsim::testing::waitExitCode;
using slungsim::testing::waitFor;

constexpr int kTolerance = 3;
const std::string kSmall = " --width 320 --height 180 ";

int countPngs(const fs::path& dir) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

/// A 1 s crosswind-hover run rendered live at the 100 Hz log rate (101 frames), with the ghost.
CliResult liveRun(const fs::path& dir) {
  return runCli("render crosswind-hover --set duration_s=1 --out " + shellQuoted(dir) + kSmall +
                "--fps 100 --frames --no-video --ghost");
}

/// The frames of `a` and `b` (k = 0 .. n-1) agree within kTolerance; returns the worst channel
/// difference.
int expectSameFrames(const fs::path& a, const fs::path& b, int n) {
  int worst = 0;
  for (int k = 0; k < n; ++k) {
    const auto x = slungsim::readPng((a / frameName(k)).string());
    const auto y = slungsim::readPng((b / frameName(k)).string());
    const auto d = slungsim::compareImages(x, y, kTolerance);
    worst = std::max(worst, d.max_channel_diff);
    EXPECT_EQ(d.pixels_over_tolerance, 0)
        << frameName(k) << ": max difference " << d.max_channel_diff;
  }
  return worst;
}

TEST(ReplayCliTest, LiveAndReplayAgreeFrameForFrameAtAnFpsThatDoesNotDivideTheRate) {
  // GIVEN 1 s of crosswind-hover at 1000 Hz, logged at the physics rate, rendered live at 30 fps
  // (frame k at tick round(100 k / 3): 0, 33, 67, 100, ...)
  TempDir tmp("replay-30fps");
  const fs::path live = tmp.path / "live", replay = tmp.path / "replay";
  const CliResult a =
      runCli("render crosswind-hover --set duration_s=1 --set rates.log_hz=1000 --out " +
             shellQuoted(live) + kSmall + "--fps 30 --frames --no-video");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  // WHEN the log is replayed at 30 fps (the row nearest each frame time: the same ticks)
  const CliResult b = runCli("render --from " + shellQuoted(live) + " --out " +
                             shellQuoted(replay) + kSmall + "--fps 30 --frames --no-video");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  // THEN 31 frames each, frame for frame the same
  ASSERT_EQ(countPngs(live / "frames"), 31);
  ASSERT_EQ(countPngs(replay / "frames"), 31);
  RecordProperty("max_channel_difference",
                 expectSameFrames(live / "frames", replay / "frames", 31));
  // The default 100 Hz log replayed at 30 fps gives as many frames (rows nearest k / 30 s).
  const fs::path coarse = tmp.path / "coarse", coarse_replay = tmp.path / "coarse-replay";
  ASSERT_EQ(runCli("run crosswind-hover --set duration_s=1 --out " + shellQuoted(coarse)).exit_code,
            0);
  const CliResult c = runCli("render --from " + shellQuoted(coarse) + " --out " +
                             shellQuoted(coarse_replay) + kSmall + "--fps 30 --frames --no-video");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(countPngs(coarse_replay / "frames"), 31);
  // ... and more frames than the log has rows per second is bad input, naming the log rate.
  const CliResult d = runCli("render --from " + shellQuoted(coarse) + " --out " +
                             shellQuoted(coarse_replay) + kSmall + "--fps 120");
  EXPECT_EQ(d.exit_code, 2) << d.output;
  EXPECT_NE(d.output.find("log rate 100 Hz"), std::string::npos) << d.output;
}

TEST(ReplayCliTest, ReplayAtTheLogRateGivesTheLiveFrames) {
  TempDir tmp("replay-equal");
  const fs::path live = tmp.path / "live", replay = tmp.path / "replay";
  const CliResult a = liveRun(live);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CliResult b =
      runCli("render --from " + shellQuoted(live) + " --out " + shellQuoted(replay) + kSmall +
             "--fps 100 --frames --no-video --ghost");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  ASSERT_EQ(countPngs(live / "frames"), 101);
  ASSERT_EQ(countPngs(replay / "frames"), 101);
  int worst = 0;
  for (int k = 0; k < 101; ++k) {
    const auto x = slungsim::readPng((live / "frames" / frameName(k)).string());
    const auto y = slungsim::readPng((replay / "frames" / frameName(k)).string());
    const auto d = slungsim::compareImages(x, y, kTolerance);
    worst = std::max(worst, d.max_channel_diff);
    EXPECT_EQ(d.pixels_over_tolerance, 0)
        << frameName(k) << ": max difference " << d.max_channel_diff;
  }
  RecordProperty("max_channel_difference", worst);
  // The frames are not all alike (the comparison can fail): the first and last differ.
  const auto first = slungsim::readPng((replay / "frames" / frameName(0)).string());
  const auto last = slungsim::readPng((replay / "frames" / frameName(100)).string());
  EXPECT_GT(slungsim::compareImages(first, last, kTolerance).pixels_over_tolerance, 100);
  // Replay runs no physics and leaves the run's files alone.
  EXPECT_FALSE(fs::exists(replay / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(replay / "summary.json"));
}

TEST(ReplayCliTest, ReplayWritesTheVideoIntoTheRunFolderAtTheDefaultRate) {
  TempDir tmp("replay-video");
  const fs::path run = tmp.path / "run";
  ASSERT_EQ(runCli("run hover --set duration_s=1 --out " + shellQuoted(run)).exit_code, 0);
  const std::string telemetry = readFile(run / "telemetry.csv");
  const CliResult r = runCli("render --from " + shellQuoted(run) + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const slungsim::VideoProbe p = slungsim::VideoProbe::probe((run / "flight.mp4").string());
  EXPECT_EQ(p.frames_decoded, 26);  // 100 Hz log, 25 fps: every 4th of 101 rows
  EXPECT_NEAR(p.fps, 25.0, 1e-6);
  EXPECT_EQ(p.width_px, 320);
  EXPECT_EQ(readFile(run / "telemetry.csv"), telemetry);
  EXPECT_NE(r.output.find("every 4 rows of the 100 Hz log"), std::string::npos) << r.output;
}

/// Runs `render --from run --out out` and checks: exit 2, the message names every word, and
/// nothing was created under `out`.
void expectBadRun(const fs::path& run, const fs::path& out,
                  std::initializer_list<const char*> words, const std::string& extra = "") {
  const CliResult r = runCli("render --from " + shellQuoted(run) + " --out " + shellQuoted(out) +
                             kSmall + "--frames " + extra);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* w : words)
    EXPECT_NE(r.output.find(w), std::string::npos) << w << ": " << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

TEST(ReplayCliTest, ABadRunFolderIsBadInputNamingTheFileAndNothingIsWritten) {
  TempDir tmp("replay-bad");
  const fs::path run = tmp.path / "run", out = tmp.path / "out";
  ASSERT_EQ(runCli("run hover --set duration_s=0.3 --out " + shellQuoted(run)).exit_code, 0);
  const std::string csv = readFile(run / "telemetry.csv");
  const std::string summary = readFile(run / "summary.json");

  expectBadRun(tmp.path / "nope", out, {"nope", "no such folder"});
  expectBadRun(run, out, {"--fps", "log rate", "100 Hz"}, "--fps 120");  // above the log rate

  std::string renamed = csv;
  renamed.replace(renamed.find("mass_x"), 6, "mass_q");
  std::ofstream(run / "telemetry.csv", std::ios::binary) << renamed;
  expectBadRun(run, out, {"telemetry.csv", "missing column 'mass_x'"});

  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv.substr(0, csv.size() / 2);
  expectBadRun(run, out, {"telemetry.csv:", "truncated"});

  std::ofstream(run / "telemetry.csv", std::ios::binary) << csv;
  fs::remove(run / "summary.json");
  expectBadRun(run, out, {"summary.json", "no such file"});
  std::ofstream(run / "summary.json") << summary.substr(0, summary.size() / 2);
  expectBadRun(run, out, {"summary.json", "not valid JSON"});
}

// Without a usable EGL vendor (GLVND told to load none), auto falls back to OSMesa and says
// why; asking for egl explicitly is then an error (exit 1, not a usage error).
TEST(ReplayCliTest, AutoFallsBackToOsmesaWithoutEglAndSaysWhy) {
  TempDir tmp("replay-fallback");
  const fs::path run = tmp.path / "run";
  ASSERT_EQ(runCli("run hover --set duration_s=0.2 --out " + shellQuoted(run)).exit_code, 0);
  const std::string no_egl = "env -u SLUNGSIM_GL __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json ";
  const std::string replay =
      std::string(SLUNGSIM_CLI_PATH) + " render --from " + shellQuoted(run) + kSmall;
  const CliResult fallback = runShell(no_egl + replay + " 2>&1");
  EXPECT_EQ(fallback.exit_code, 0) << fallback.output;
  EXPECT_NE(fallback.output.find("GL osmesa"), std::string::npos) << fallback.output;
  EXPECT_NE(fallback.output.find("EGL not used: EglContext"), std::string::npos) << fallback.output;
  const CliResult forced = runShell(no_egl + replay + " --gl egl 2>&1");
  EXPECT_EQ(forced.exit_code, 1) << forced.output;
  EXPECT_NE(forced.output.find("EglContext"), std::string::npos) << forced.output;
}

TEST(ReplayCliTest, InterruptFinishesAValidVideoWithTheFramesSoFar) {
  TempDir tmp("replay-interrupt");
  const fs::path run = tmp.path / "run";
  ASSERT_EQ(runCli("run hover --set duration_s=120 --out " + shellQuoted(run)).exit_code, 0);
  const fs::path out = tmp.path / "out";
  fs::create_directories(out);
  const pid_t pid = spawnCli({"render", "--from", run.string(), "--out", out.string(), "--width",
                              "320", "--height", "180"},
                             tmp.path / "stderr.txt");
  ASSERT_GT(pid, 0);
  const fs::path part = out / ("flight.mp4.tmp" + std::to_string(pid));
  const bool encoding = waitFor(
      out, [&] { return fileSize(part) > 4096; }, std::chrono::seconds(60));
  ::kill(pid, SIGINT);
  const int exit_code = waitExitCode(pid);
  ASSERT_TRUE(encoding) << readFile(tmp.path / "stderr.txt");
  EXPECT_EQ(exit_code, 130) << readFile(tmp.path / "stderr.txt");
  const slungsim::VideoProbe p = slungsim::VideoProbe::probe((out / "flight.mp4").string());
  EXPECT_GE(p.frames_decoded, 2);
  EXPECT_LT(p.frames_decoded, 3001);  // 120 s at 25 fps would be 3001
  EXPECT_FALSE(fs::exists(part));
}

TEST(ReplayCliTest, ScenarioAndFromTogetherOrNeitherAreUsageErrors) {
  TempDir tmp("replay-usage");
  const fs::path out = tmp.path / "out";
  for (const std::string& args :
       {"render hover --from " + shellQuoted(tmp.path) + " --out " + shellQuoted(out),
        "render --from " + shellQuoted(tmp.path) + " --set duration_s=1 --out " + shellQuoted(out),
        "render --out " + shellQuoted(out)}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(ReplayCliTest, GlBackEndComesFromTheFlagThenTheEnvironment) {
  TempDir tmp("replay-gl");
  const fs::path run = tmp.path / "run";
  ASSERT_EQ(runCli("run hover --set duration_s=0.2 --out " + shellQuoted(run)).exit_code, 0);
  const std::string replay = " render --from " + shellQuoted(run) + kSmall + "--fps 25 ";
  const std::string cli = std::string(SLUNGSIM_CLI_PATH);
  auto withEnv = [&](const std::string& env, const std::string& args) {
    return runShell("env " + env + " " + cli + args + " 2>&1");
  };
  // auto is EGL where surfaceless EGL works (this project's machine), else OSMesa.
  const std::string& no_egl = slungsim::test::eglUnavailableReason();
  EXPECT_NE(withEnv("-u SLUNGSIM_GL", replay).output.find(no_egl.empty() ? "GL egl" : "GL osmesa"),
            std::string::npos)
      << no_egl;
  EXPECT_NE(withEnv("-u SLUNGSIM_GL", replay + "--gl osmesa").output.find("GL osmesa"),
            std::string::npos);
  EXPECT_NE(withEnv("SLUNGSIM_GL=osmesa", replay).output.find("GL osmesa"), std::string::npos);
  EXPECT_NE(withEnv("SLUNGSIM_GL=egl", replay + "--gl osmesa").output.find("GL osmesa"),
            std::string::npos)
      << "the flag wins";
  if (no_egl.empty()) {
    EXPECT_NE(withEnv("SLUNGSIM_GL=osmesa", replay + "--gl egl").output.find("GL egl"),
              std::string::npos)
        << "the flag wins";
  }
  // The live render reports its back end the same way.
  const CliResult live = withEnv("SLUNGSIM_GL=osmesa", " render hover --set duration_s=0.1 --out " +
                                                           shellQuoted(tmp.path / "live") + kSmall);
  EXPECT_EQ(live.exit_code, 0) << live.output;
  EXPECT_NE(live.output.find("GL osmesa"), std::string::npos) << live.output;

  const fs::path out = tmp.path / "out";
  const CliResult bad_flag = runCli("render hover --gl vulkan --out " + shellQuoted(out));
  EXPECT_EQ(bad_flag.exit_code, 2) << bad_flag.output;
  EXPECT_NE(bad_flag.output.find("--gl"), std::string::npos) << bad_flag.output;
  EXPECT_NE(bad_flag.output.find("'vulkan'"), std::string::npos) << bad_flag.output;
  const CliResult bad_env = withEnv("SLUNGSIM_GL=bogus", " render hover --out " + shellQuoted(out));
  EXPECT_EQ(bad_env.exit_code, 2) << bad_env.output;
  EXPECT_NE(bad_env.output.find("SLUNGSIM_GL"), std::string::npos) << bad_env.output;
  EXPECT_NE(bad_env.output.find("'bogus'"), std::string::npos) << bad_env.output;
  const CliResult bad_run = runCli("run hover --video " + shellQuoted(out / "v.mp4") +
                                   " --gl x --out " + shellQuoted(out));
  EXPECT_EQ(bad_run.exit_code, 2) << bad_run.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
