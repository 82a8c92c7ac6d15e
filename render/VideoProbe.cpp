#include "render/VideoProbe.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <cstdint>
#include <fstream>
#include <memory>
#include <stdexcept>
#include "render/AvHandles.hpp"

namespace slungsim {

namespace {

/// True if the top-level 'moov' box comes before 'mdat'.
bool moovFirst(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t pos = 0;
  for (int i = 0; i < 64 && in; ++i) {
    unsigned char h[8];
    in.seekg(static_cast<std::streamoff>(pos));
    if (!in.read(reinterpret_cast<char*>(h), 8)) break;
    std::uint64_t size = (std::uint64_t{h[0]} << 24) | (h[1] << 16) | (h[2] << 8) | h[3];
    const std::string type(reinterpret_cast<char*>(h + 4), 4);
    if (type == "moov") return true;
    if (type == "mdat") return false;
    if (size == 1) {
      unsigned char l[8];
      if (!in.read(reinterpret_cast<char*>(l), 8)) break;
      size = 0;
      for (unsigned char b : l) size = (size << 8) | b;
    }
    if (size < 8) break;
    pos += size;
  }
  return false;
}
}  // namespace

VideoProbe VideoProbe::probe(const std::string& path) {
  AVFormatContext* raw = nullptr;
  if (avformat_open_input(&raw, path.c_str(), nullptr, nullptr) < 0) {
    throw std::runtime_error("VideoProbe: cannot open '" + path + "'");
  }
  std::unique_ptr<AVFormatContext, av::InputDeleter> fmt(raw);
  if (avformat_find_stream_info(fmt.get(), nullptr) < 0) {
    throw std::runtime_error("VideoProbe: no stream info in '" + path + "'");
  }
  const AVCodec* dec = nullptr;
  const int si = av_find_best_stream(fmt.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &dec, 0);
  if (si < 0 || !dec) throw std::runtime_error("VideoProbe: no video stream in '" + path + "'");
  AVStream* st = fmt->streams[si];
  std::unique_ptr<AVCodecContext, av::CodecContextDeleter> ctx(avcodec_alloc_context3(dec));
  avcodec_parameters_to_context(ctx.get(), st->codecpar);
  if (avcodec_open2(ctx.get(), dec, nullptr) < 0) {
    throw std::runtime_error("VideoProbe: cannot open decoder for '" + path + "'");
  }
  VideoProbe out;
  out.codec_name = dec->name;
  out.fps = av_q2d(st->avg_frame_rate);
  out.time_base_num = st->time_base.num;
  out.time_base_den = st->time_base.den;
  out.moov_before_mdat = moovFirst(path);
  std::unique_ptr<AVPacket, av::PacketDeleter> pkt(av_packet_alloc());
  std::unique_ptr<AVFrame, av::FrameDeleter> frame(av_frame_alloc());
  auto receive = [&] {
    while (avcodec_receive_frame(ctx.get(), frame.get()) == 0) {
      ++out.frames_decoded;
      out.frame_pts.push_back(frame->best_effort_timestamp);
      out.width_px = frame->width;
      out.height_px = frame->height;
      const char* name = av_get_pix_fmt_name(static_cast<AVPixelFormat>(frame->format));
      out.pixel_format = name ? name : "?";
      av_frame_unref(frame.get());
    }
  };
  while (av_read_frame(fmt.get(), pkt.get()) >= 0) {
    if (pkt->stream_index == si) {
      if (avcodec_send_packet(ctx.get(), pkt.get()) < 0) {
        av_packet_unref(pkt.get());
        throw std::runtime_error("VideoProbe: decode error in '" + path + "'");
      }
      receive();
    }
    av_packet_unref(pkt.get());
  }
  avcodec_send_packet(ctx.get(), nullptr);
  receive();
  return out;
}

}  // namespace slungsim
