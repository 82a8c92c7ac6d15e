// FrameWriter: PNGs appear under their final name only when complete; a failed write (a full
// disk) leaves neither the PNG nor its temporary.

#include "render/FrameWriter.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "RenderTestUtil.hpp"

namespace slungsim {
namespace {

Image noiseImage(int width_px, int height_px) {
  Image img;
  img.width_px = width_px;
  img.height_px = height_px;
  img.rgba.resize(static_cast<std::size_t>(width_px) * height_px * 4);
  unsigned state = 12345;  // incompressible pixels: the PNG is about as large as the raw image
  for (auto& byte : img.rgba) {
    state = state * 1103515245u + 12345u;
    byte = static_cast<std::uint8_t>(state >> 16);
  }
  return img;
}

TEST(FrameWriterTest, WritesTheFinalNameAndNoTemporary) {
  test::TempDir dir("frame_writer_ok");
  const FrameWriter writer((dir.path / "frames").string());
  const std::string path = writer.write(noiseImage(64, 32), 7);
  EXPECT_EQ(path, (dir.path / "frames" / "frame_000007.png").string());
  EXPECT_GT(std::filesystem::file_size(path), 64u * 32u * 3u / 2u);
  EXPECT_TRUE(test::temporariesIn(dir.path).empty());
}

TEST(FrameWriterTest, GivenTheDiskFillsWhenWritingThenErrorNamesTheFileAndNothingIsLeft) {
  test::TempDir dir("frame_writer_full");
  const FrameWriter writer(dir.path.string());
  const std::string tmp = writer.framePath(1) + ".tmp" + std::to_string(::getpid());
  try {
    const test::FileSizeLimit full(4096);  // the PNG needs about 24 KiB
    writer.write(noiseImage(128, 64), 1);
    FAIL() << "expected the write to fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(tmp), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(writer.framePath(1)));
  EXPECT_TRUE(test::temporariesIn(dir.path).empty())
      << "left behind: " << test::temporariesIn(dir.path).front();
}

}  // namespace
}  // namespace slungsim
