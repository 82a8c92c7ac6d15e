#pragma once
// Writes images as 8-bit RGB PNG (libpng). Each file is written to NAME.tmp<pid> and renamed, so a
// killed render never leaves a truncated PNG under the final name; on any failure (a full disk)
// the temporary is removed. Output bytes depend only on
// the pixels (no timestamps), so the same frame gives identical files.

#include <string>

#include "render/Image.hpp"

namespace slungsim {

class FrameWriter {
 public:
  /// Creates the directory if needed; throws std::runtime_error if it cannot.
  explicit FrameWriter(std::string directory, int compression_level = 3);
  /// Writes DIR/frame_NNNNNN.png and returns its path.
  std::string write(const Image& image, int frame_index) const;
  /// Writes any path (atomically, as above).
  static void writePng(const Image& image, const std::string& path, int compression_level = 3);
  std::string framePath(int frame_index) const;

 private:
  std::string directory_;
  int compression_level_;
};

}  // namespace slungsim
