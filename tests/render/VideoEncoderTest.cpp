// VideoEncoder: the MP4 is written as PATH.tmp<pid> and renamed when finished; every failure
// (a full disk while encoding, at the header or at the trailer) removes the temporary.

#include "render/VideoEncoder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "RenderTestUtil.hpp"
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

}  // namespace
}  // namespace slungsim
