#include "render/Yuv420Converter.hpp"

extern "C" {
#include <libswscale/swscale.h>
}

#include <stdexcept>

namespace slungsim {

void Yuv420Converter::Deleter::operator()(SwsContext* s) const {
  sws_freeContext(s);
}

Yuv420Converter::Yuv420Converter(int width_px, int height_px)
    : width_px_(width_px),
      height_px_(height_px),
      sws_(sws_getContext(width_px, height_px, AV_PIX_FMT_RGBA, width_px, height_px,
                          AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_FULL_CHR_H_INP, nullptr, nullptr,
                          nullptr)) {
  if (!sws_) throw std::runtime_error("Yuv420Converter: sws_getContext failed");
}

Yuv420Converter::~Yuv420Converter() = default;

void Yuv420Converter::convert(const std::uint8_t* rgba, std::uint8_t* const planes[3],
                              const int strides[3]) const {
  const std::uint8_t* src[1] = {rgba};
  const int src_stride[1] = {4 * width_px_};
  sws_scale(sws_.get(), src, src_stride, 0, height_px_, planes, strides);
}

}  // namespace slungsim
