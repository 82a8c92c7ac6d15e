// VideoEncoder: the MP4 is written as PATH.tmp<pid> and renamed when finished; every failure
// (a full disk while encoding, at the header or at the trailer) removes the temporary.

#include "render/VideoEncoder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "RenderTestUtil.hpp"
#include "render/RenderConfig.hpp"
#include "render/VideoProbe.hpp"

namespace slungsim {
namespace {

constexpr int kWidth = 64, kHeight = 48;

std::vector<std::uint8_t> frame(int k) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
  unsigned state = 777u + static_cast<unsigned>(k);  // noise: hard to compress, many bytes
  for (auto& byte : rgba) {
    state = state * 1103515245u + 12345u;
    byte = static_cast<std::uint8_t>(state >> 16);
  }
  return rgba;
}

TEST(VideoEncoderTest, WritesUnderAPerProcessTemporaryAndRenamesWhenFinished) {
  test::TempDir dir("encoder_ok");
  const std::string path = (dir.path / "v.mp4").string();
  VideoEncoder encoder(path, kWidth, kHeight, 25.0);
  for (int k = 0; k < 5; ++k) encoder.encode(frame(k).data());
  EXPECT_TRUE(std::filesystem::exists(path + ".tmp" + std::to_string(::getpid())));
  EXPECT_FALSE(std::filesystem::exists(path));
  encoder.finish();
  EXPECT_TRUE(test::temporariesIn(dir.path).empty());
  EXPECT_EQ(VideoProbe::probe(path).frames_decoded, 5);
}

// A full disk at different points: no room for the header, then a little room for frames.
TEST(VideoEncoderTest, GivenTheDiskFillsWhenEncodingThenErrorNamesTheFileAndNothingIsLeft) {
  for (const rlim_t limit : {rlim_t{0}, rlim_t{2000}, rlim_t{20000}}) {
    test::TempDir dir("encoder_full");
    const std::string path = (dir.path / "v.mp4").string();
    std::string message;
    try {
      const test::FileSizeLimit full(limit);
      VideoEncoder encoder(path, kWidth, kHeight, 25.0);
      for (int k = 0; k < 30; ++k) encoder.encode(frame(k).data());
      encoder.finish();
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    EXPECT_NE(message.find(path + ".tmp"), std::string::npos) << limit << ": " << message;
    EXPECT_FALSE(std::filesystem::exists(path)) << limit;
    EXPECT_TRUE(test::temporariesIn(dir.path).empty()) << limit;
  }
}

// The same frames give the same MP4 bytes (the conversion is plain integer arithmetic, x264's
// frame threads are deterministic, the muxer writes no time stamp).
TEST(VideoEncoderTest, SameFramesGiveIdenticalBytes) {
  test::TempDir dir("encoder_same");
  std::vector<std::string> bytes;
  for (int run = 0; run < 2; ++run) {
    const std::string path = (dir.path / (run == 0 ? "a.mp4" : "b.mp4")).string();
    VideoEncoder::Options o;
    o.threads = 2;
    VideoEncoder encoder(path, kWidth, kHeight, 25.0, o);
    for (int k = 0; k < 12; ++k) encoder.encode(frame(k).data());
    encoder.finish();
    std::ifstream in(path, std::ios::binary);
    bytes.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(bytes[0].size(), 1000u);
  EXPECT_TRUE(bytes[0] == bytes[1]) << "two runs with 2 encoder threads differ";
}

// The default encoder (what FlightRecorder uses) runs x264 on the calling thread, FrameWorker's:
// it starts no threads of its own (frame threads cost more CPU a frame for the same output).
TEST(VideoEncoderTest, TheDefaultEncoderStartsNoThreads) {
  auto threads = [] {
    const auto tasks = std::filesystem::directory_iterator("/proc/self/task");
    return std::distance(std::filesystem::begin(tasks), std::filesystem::end(tasks));
  };
  const test::TempDir dir("slungsim_encoder_threads");
  const long before = threads();
  VideoEncoder encoder((dir.path / "t.mp4").string(), kWidth, kHeight, 25.0);
  for (int k = 0; k < 4; ++k) encoder.encode(frame(k).data());
  EXPECT_EQ(threads(), before);
  encoder.finish();
  EXPECT_EQ(RenderConfig{}.video_threads, VideoEncoder::Options{}.threads);
}

}  // namespace
}  // namespace slungsim
