// slungsim render / run --video, end to end through the binary: exit codes, the MP4 (decoded with
// VideoProbe), PNG frames, the fps check and Ctrl-C.
//
// Frame-count rule: one frame every physics_rate / fps ticks from t = 0, plus the final state,
// so a complete run gives ceil(duration * fps) + 1 frames (1 s at 25 fps: 26).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/CliTestSupport.hpp"
#include "render/VideoProbe.hpp"

namespace {

namespace fs = std::filesystem;
using slungsim::VideoProbe;
using slungsim::testing::fileSize;
using slungsim::testing::spawnCli;
using slungsim::testing::waitExitCode;
using slungsim::testing::waitFor;

struct CliResult {
  int exit_code = -1;
  std::string stderr_text;
};

class RenderCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("slungsim_render_cli_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs slungsim with `args` (shell words), stdout discarded, stderr captured.
  CliResult cli(const std::string& args) const {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd =
        std::string("'") + SLUNGSIM_CLI_PATH + "' " + args + " >/dev/null 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    r.stderr_text = ss.str();
    return r;
  }

  static int countFiles(const fs::path& dir, const std::string& ext) {
    int n = 0;
    if (!fs::is_directory(dir)) return 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ext;
    return n;
  }

  /// Any temporary (NAME.tmp<pid>) left in `dir`?
  static bool anyTmpLeft(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
    }
    return false;
  }

  fs::path dir_;
};

TEST_F(RenderCliTest, RenderWritesAnMp4WithOneFramePerPeriodPlusTheFinalState) {
  const CliResult r = cli("render hover --set duration_s=1 --out '" + dir_.string() +
                          "' --width 320 --height 180 --fps 25");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const fs::path video = dir_ / "flight.mp4";
  ASSERT_TRUE(fs::exists(video)) << r.stderr_text;
  const VideoProbe p = VideoProbe::probe(video.string());
  EXPECT_EQ(p.frames_decoded, 26);  // t = 0, 0.04, ..., 1.0
  EXPECT_EQ(p.width_px, 320);
  EXPECT_EQ(p.height_px, 180);
  EXPECT_NEAR(p.fps, 25.0, 1e-6);
  EXPECT_EQ(p.codec_name, "h264");
  EXPECT_EQ(p.pixel_format, "yuv420p");
  EXPECT_TRUE(p.moov_before_mdat);
  // It is a run: telemetry and summary too, and nothing half-written.
  EXPECT_TRUE(fs::exists(dir_ / "telemetry.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
  EXPECT_FALSE(anyTmpLeft(dir_));
}

TEST_F(RenderCliTest, FramesFlagWritesOnePngPerFrame) {
  const CliResult r = cli("render hover --set duration_s=1 --out '" + dir_.string() +
                          "' --width 320 --height 180 --fps 25 --frames --no-video --camera side");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(countFiles(dir_ / "frames", ".png"), 26);
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "frame_000025.png"));
  EXPECT_FALSE(fs::exists(dir_ / "flight.mp4"));
  EXPECT_FALSE(anyTmpLeft(dir_));
  // A shorter re-render into the same folder leaves no stale frames of the first one, and does
  // not touch other files there.
  std::ofstream(dir_ / "frames" / "notes.txt") << "mine\n";
  const CliResult again = cli("render hover --set duration_s=0.4 --out '" + dir_.string() +
                              "' --width 320 --height 180 --fps 25 --frames --no-video");
  ASSERT_EQ(again.exit_code, 0) << again.stderr_text;
  EXPECT_EQ(countFiles(dir_ / "frames", ".png"), 11);
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "notes.txt"));
}

TEST_F(RenderCliTest, AnyFpsUpToThePhysicsRateGivesAConstantFrameRateVideo) {
  // GIVEN 1 s of hover at 1000 Hz and 30 fps, which does not divide it (33.3 ticks a frame)
  const CliResult r = cli("render hover --set duration_s=1 --out '" + dir_.string() +
                          "' --width 320 --height 180 --fps 30 --frames");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  // THEN frames k = 0..30 (frame 30 at tick 1000, the final state): 31 frames and PNGs
  EXPECT_EQ(countFiles(dir_ / "frames", ".png"), 31);
  const VideoProbe p = VideoProbe::probe((dir_ / "flight.mp4").string());
  EXPECT_EQ(p.frames_decoded, 31);
  // ... with exact constant-rate timestamps: frame k at pts * time base = k / 30 s exactly (the
  // MP4 muxer keeps its own time base, 1/15360 s here: 512 per frame), integers compared.
  EXPECT_DOUBLE_EQ(p.fps, 30.0);
  ASSERT_EQ(p.frame_pts.size(), 31u);
  ASSERT_GT(p.time_base_num, 0);
  for (int k = 0; k < 31; ++k) {
    EXPECT_EQ(p.frame_pts[k] * p.time_base_num * 30, static_cast<long long>(k) * p.time_base_den)
        << "frame " << k << ": pts " << p.frame_pts[k] << " in " << p.time_base_num << "/"
        << p.time_base_den << " s";
  }
  // 60 fps too: frames 0..60.
  const CliResult sixty = cli("render hover --set duration_s=1 --out '" + dir_.string() +
                              "' --width 320 --height 180 --fps 60");
  ASSERT_EQ(sixty.exit_code, 0) << sixty.stderr_text;
  EXPECT_EQ(VideoProbe::probe((dir_ / "flight.mp4").string()).frames_decoded, 61);
}

TEST_F(RenderCliTest, FpsAboveThePhysicsRateIsBadInput) {
  const CliResult r = cli("render hover --set duration_s=1 --set rates.physics_hz=500 --out '" +
                          dir_.string() + "' --width 320 --height 180 --fps 600");
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("--fps"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("500 Hz"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(fs::exists(dir_ / "flight.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));  // rejected before simulating

  const CliResult odd = cli("render hover --set duration_s=1 --out '" + dir_.string() +
                            "' --width 321 --height 180 --fps 25");
  EXPECT_EQ(odd.exit_code, 2) << odd.stderr_text;  // yuv420p needs even sizes
  EXPECT_NE(odd.stderr_text.find("even"), std::string::npos) << odd.stderr_text;
}

TEST_F(RenderCliTest, RunWithVideoRendersInTheSamePassAtTheDefaultFps) {
  const fs::path video = dir_ / "sub" / "run.mp4";
  const CliResult r = cli("run hover --set duration_s=1 --out '" + dir_.string() + "' --video '" +
                          video.string() + "' --width 320 --height 180 --camera side-ortho");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  ASSERT_TRUE(fs::exists(video)) << r.stderr_text;
  const VideoProbe p = VideoProbe::probe(video.string());
  EXPECT_NEAR(p.fps, 25.0, 1e-6);   // default: the whole rate nearest 30 dividing 1000 Hz
  EXPECT_EQ(p.frames_decoded, 26);  // 1 s at 25 fps + the final state
  EXPECT_EQ(p.width_px, 320);
  EXPECT_EQ(p.height_px, 180);
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));
  EXPECT_FALSE(anyTmpLeft(dir_));
}

TEST_F(RenderCliTest, InterruptFinishesAValidVideoWithTheFramesSoFar) {
  const pid_t pid = spawnCli({"render", "hover", "--set", "duration_s=60", "--out", dir_.string(),
                              "--width", "320", "--height", "180", "--fps", "25"},
                             dir_ / "stderr.txt");
  ASSERT_GT(pid, 0);
  // Ctrl-C once frames are being encoded: the encoder's own temporary has received data (avio
  // flushes in 32 KiB blocks, about 50 frames at this size).
  const fs::path tmp = dir_ / ("flight.mp4.tmp" + std::to_string(pid));
  const bool encoding = waitFor(
      dir_, [&] { return fileSize(tmp) > 4096; }, std::chrono::seconds(60));
  ::kill(pid, SIGINT);
  const int exit_code = waitExitCode(pid);
  ASSERT_TRUE(encoding) << "no encoded frames in " << tmp << " after 60 s";
  EXPECT_EQ(exit_code, 130);
  const fs::path video = dir_ / "flight.mp4";
  ASSERT_TRUE(fs::exists(video));
  const VideoProbe p = VideoProbe::probe(video.string());
  EXPECT_GE(p.frames_decoded, 2);
  EXPECT_LT(p.frames_decoded, 1501);
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));
  EXPECT_FALSE(anyTmpLeft(dir_));
}

// Two renders into one --out used to share flight.mp4.tmp (10/10 broken videos): each process
// now has its own temporary, so both finish and the last rename leaves a whole video. The test
// holds the folder's lock (which a render takes to rename its telemetry and summary, before it
// finishes its video), so both renders have encoded their frames into their temporaries and
// wait at the same time: they overlap every time, not when the scheduler lets them.
TEST_F(RenderCliTest, TwoConcurrentRendersIntoOneFolderBothLeaveAValidVideo) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  slungsim::testing::HeldFolderLock lock(out);
  ASSERT_TRUE(lock.held());
  const std::vector<std::string> args = {"render",   "hover",      "--set",   "duration_s=1",
                                         "--out",    out.string(), "--width", "320",
                                         "--height", "180",        "--fps",   "25"};
  const pid_t a = spawnCli(args, dir_ / "stderr_a.txt");
  const pid_t b = spawnCli(args, dir_ / "stderr_b.txt");
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  const bool both_wait =
      slungsim::testing::waitUntilBlockedOnFlock(out, {a, b}, std::chrono::minutes(5));
  std::vector<fs::path> videos_in_progress;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename().string().rfind("flight.mp4.tmp", 0) == 0) {
      videos_in_progress.push_back(e.path());
    }
  }
  lock.release();
  const int exit_a = waitExitCode(a);
  const int exit_b = waitExitCode(b);
  std::ifstream err_a(dir_ / "stderr_a.txt"), err_b(dir_ / "stderr_b.txt");
  std::stringstream text;
  text << err_a.rdbuf() << err_b.rdbuf();
  ASSERT_TRUE(both_wait) << "the renders did not both wait for the folder's lock\n" << text.str();
  EXPECT_EQ(videos_in_progress.size(), 2u) << "two renders, two video temporaries at once";
  EXPECT_EQ(exit_a, 0) << text.str();
  EXPECT_EQ(exit_b, 0) << text.str();
  const VideoProbe p = VideoProbe::probe((out / "flight.mp4").string());
  EXPECT_EQ(p.frames_decoded, 26);
  EXPECT_EQ(p.codec_name, "h264");
  EXPECT_TRUE(fs::exists(out / "telemetry.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(anyTmpLeft(out));
}

// Every bad video option is a usage error (exit 2) found before the output folder is created
// or anything is simulated.
TEST_F(RenderCliTest, EveryBadVideoOptionIsBadInputBeforeAnythingIsCreated) {
  const fs::path out = dir_ / "out";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--fps 1e-300", "--fps"},
      {"--fps 0.0005", "--fps"},
      {"--fps -25", "--fps"},
      {"--fps nan", "--fps"},
      {"--fps inf", "--fps"},
      {"--fps 5000", "--fps"},
      {"--x264-preset bogus", "--x264-preset"},
      {"--width 0", "--width"},
      {"--width 100000", "--width"},
      {"--height -180", "--height"},
      {"--width 321", "--width"},
      {"--height 15", "--height"},
      {"--camera drone", "--camera"},
      {"--aa ssaa", "--aa"},
      {"--width abc", "--width"}};
  for (const auto& [option, name] : cases) {
    const CliResult r =
        cli("render hover --set duration_s=0.2 --out '" + out.string() + "' " + option);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(name), std::string::npos) << option << ": " << r.stderr_text;
    EXPECT_FALSE(fs::exists(out)) << option << " created the output folder";
  }
  // The same rules on run --video: nothing written, no simulation.
  const CliResult r = cli("run hover --set duration_s=0.2 --out '" + out.string() + "' --video '" +
                          (out / "v.mp4").string() + "' --fps 1e-300");
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
