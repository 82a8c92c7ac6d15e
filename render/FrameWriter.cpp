#include "render/FrameWriter.hpp"

#include <png.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace slungsim {

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
struct PngWriteStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriteStruct() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};
void pngWarning(png_structp, png_const_charp) {}

/// The temporary PNG: removed on every path that does not rename it into place.
struct TempPath {
  std::string path;
  bool keep = false;
  ~TempPath() {
    if (keep) return;
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

/// Encodes `image` into the open `file`; throws std::runtime_error naming `tmp` on failure.
void encodePng(const Image& image, std::FILE* file, const std::string& tmp, int compression_level) {
  PngWriteStruct s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, pngWarning);
  if (!s.png) throw std::runtime_error("FrameWriter: png_create_write_struct failed");
  s.info = png_create_info_struct(s.png);
  if (!s.info) throw std::runtime_error("FrameWriter: png_create_info_struct failed");
  // libpng reports errors by longjmp; only trivially destructible state lives below here.
  if (setjmp(png_jmpbuf(s.png))) {
    throw std::runtime_error("FrameWriter: libpng failed writing '" + tmp +
                             "': " + std::strerror(errno));
  }
  png_init_io(s.png, file);
  png_set_compression_level(s.png, compression_level);
  png_set_filter(s.png, 0, PNG_FILTER_SUB | PNG_FILTER_UP);
  png_set_IHDR(s.png, s.info, static_cast<png_uint_32>(image.width_px),
               static_cast<png_uint_32>(image.height_px), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(s.png, s.info);
  png_set_filler(s.png, 0, PNG_FILLER_AFTER);  // rows are RGBA; drop the alpha byte
  for (int y = 0; y < image.height_px; ++y) {
    png_write_row(s.png, const_cast<png_bytep>(image.pixel(0, y)));
  }
  png_write_end(s.png, nullptr);
}
}  // namespace

FrameWriter::FrameWriter(std::string directory, int compression_level)
    : directory_(std::move(directory)), compression_level_(compression_level) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw std::runtime_error("FrameWriter: cannot create frames directory '" + directory_ +
                             "': " + ec.message());
  }
}

std::string FrameWriter::framePath(int frame_index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", frame_index);
  return (std::filesystem::path(directory_) / name).string();
}

std::string FrameWriter::write(const Image& image, int frame_index) const {
  const std::string path = framePath(frame_index);
  writePng(image, path, compression_level_);
  return path;
}

void FrameWriter::writePng(const Image& image, const std::string& path, int compression_level) {
  if (image.width_px <= 0 || image.height_px <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width_px) * image.height_px * 4u) {
    throw std::invalid_argument("FrameWriter: image has no pixels or a wrong buffer size");
  }
  TempPath tmp{path + ".tmp" + std::to_string(::getpid())};  // unique per process
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(tmp.path.c_str(), "wb"));
    if (!file) {
      throw std::runtime_error("FrameWriter: cannot open '" + tmp.path +
                               "' for writing: " + std::strerror(errno));
    }
    encodePng(image, file.get(), tmp.path, compression_level);
    // Buffered data reaches the file only here: a full disk shows in fflush or fclose.
    const bool flushed = std::fflush(file.get()) == 0;
    const int flush_errno = errno;
    const bool closed = std::fclose(file.release()) == 0;
    const int error = flushed ? errno : flush_errno;
    if (!flushed || !closed) {
      throw std::runtime_error("FrameWriter: cannot write '" + tmp.path +
                               "': " + std::strerror(error));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp.path, path, ec);
  if (ec) {
    throw std::runtime_error("FrameWriter: cannot rename '" + tmp.path + "' to '" + path +
                             "': " + ec.message());
  }
  tmp.keep = true;
}

}  // namespace slungsim
