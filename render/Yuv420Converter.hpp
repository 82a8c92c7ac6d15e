#pragma once
// RGBA -> yuv420p (BT.601, limited range) by libswscale, the one conversion VideoEncoder and
// bench/render_bench use. SWS_BILINEAR | SWS_FULL_CHR_H_INP: the chroma is filtered from every
// RGBA column (a 2:1 tent, taps 1/8 3/8 3/8 1/8 over columns 2i-1 .. 2i+2, centred between
// columns 2i and 2i+1 as before) instead of the average of the column pair 2i, 2i+1 (a box):
// libswscale's full-chroma input path is the faster one here (1.2 instead of 2.1 ms a 720p frame,
// bench/render_bench BM_Convert_*; presumably SIMD input functions for RGBA, not profiled
// further). Luma is byte-identical; chroma differs only at colour edges (3 % of the bench
// flight's chroma bytes, at most 13 levels).

#include <cstdint>
#include <memory>

struct SwsContext;

namespace slungsim {

class Yuv420Converter {
 public:
  /// width_px and height_px even and positive; throws std::runtime_error if libswscale refuses.
  Yuv420Converter(int width_px, int height_px);
  ~Yuv420Converter();
  Yuv420Converter(const Yuv420Converter&) = delete;
  Yuv420Converter& operator=(const Yuv420Converter&) = delete;

  /// rgba: width_px * height_px * 4 bytes, rows top to bottom; planes Y, U, V with their strides.
  void convert(const std::uint8_t* rgba, std::uint8_t* const planes[3], const int strides[3]) const;

 private:
  struct Deleter {
    void operator()(SwsContext* s) const;
  };
  int width_px_, height_px_;
  std::unique_ptr<SwsContext, Deleter> sws_;
};

}  // namespace slungsim
