#include "render/FrameWriter.hpp"

#include <png.h>

#include <cstdio>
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
  const std::string tmp = path + ".tmp";
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(tmp.c_str(), "wb"));
    if (!file) throw std::runtime_error("FrameWriter: cannot open '" + tmp + "' for writing");
    PngWriteStruct s;
    s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, pngWarning);
    if (!s.png) throw std::runtime_error("FrameWriter: png_create_write_struct failed");
    s.info = png_create_info_struct(s.png);
    if (!s.info) throw std::runtime_error("FrameWriter: png_create_info_struct failed");
    // libpng reports errors by longjmp; only trivially destructible state lives below here.
    if (setjmp(png_jmpbuf(s.png))) {
      throw std::runtime_error("FrameWriter: libpng failed writing '" + tmp + "'");
    }
    png_init_io(s.png, file.get());
    png_set_compression_level(s.png, compression_level);
    png_set_filter(s.png, 0, PNG_FILTER_SUB | PNG_FILTER_UP);
    png_set_IHDR(s.png, s.info, static_cast<png_uint_32>(image.width_px),
                 static_cast<png_uint_32>(image.height_px), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(s.png, s.info);
    png_set_filler(s.png, 0, PNG_FILLER_AFTER);  // rows are RGBA; drop the alpha byte
    for (int y = 0; y < image.height_px; ++y) {
      png_write_row(s.png, const_cast<png_bytep>(image.pixel(0, y)));
    }
    png_write_end(s.png, nullptr);
    if (std::fflush(file.get()) != 0) {
      throw std::runtime_error("FrameWriter: write to '" + tmp + "' failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("FrameWriter: cannot rename '" + tmp + "' to '" + path + "'");
  }
}

}  // namespace slungsim
