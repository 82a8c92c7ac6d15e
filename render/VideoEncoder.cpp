#include "render/VideoEncoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

#include <unistd.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include "render/AvHandles.hpp"
#include "render/Yuv420Converter.hpp"

namespace slungsim {

namespace {
void check(int err, const char* what) {
  if (err < 0)
    throw std::runtime_error(std::string("VideoEncoder: ") + what + ": " + av::errorText(err));
}
struct FormatDeleter {
  void operator()(AVFormatContext* f) const {
    if (f->pb) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};

/// Removes the temporary file unless it was renamed into place. A member of Impl declared
/// before the format context, so it runs after the file is closed, also when the constructor
/// throws half-way (a full disk in avformat_write_header).
struct TempFileGuard {
  std::string path;
  bool renamed = false;
  ~TempFileGuard() {
    if (renamed || path.empty()) return;
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};
/// Even positive dimensions (yuv420p halves both), a frame rate in (0, 1000], a path.
void checkArguments(const std::string& path, int width_px, int height_px, double fps) {
  if (width_px <= 0 || height_px <= 0 || width_px % 2 || height_px % 2) {
    throw std::invalid_argument(
        "VideoEncoder: width_px and height_px must be positive and even "
        "(yuv420p), got " +
        std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  if (!(fps > 0.0 && fps <= 1000.0)) {
    throw std::invalid_argument("VideoEncoder: fps must be in (0, 1000]");
  }
  if (path.empty()) throw std::invalid_argument("VideoEncoder: empty video path");
}
}  // namespace

struct VideoEncoder::Impl {
  std::string path, tmp_path;
  TempFileGuard tmp_guard;
  int width, height;
  std::unique_ptr<AVFormatContext, FormatDeleter> fmt;
  std::unique_ptr<AVCodecContext, av::CodecContextDeleter> codec;
  std::unique_ptr<AVFrame, av::FrameDeleter> frame;
  std::unique_ptr<AVPacket, av::PacketDeleter> packet;
  std::optional<Yuv420Converter> converter;
  AVStream* stream = nullptr;
  std::int64_t next_pts = 0;
  bool finished = false;

  void drain() {
    for (;;) {
      const int r = avcodec_receive_packet(codec.get(), packet.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "avcodec_receive_packet");
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      checkWrite("av_interleaved_write_frame", av_interleaved_write_frame(fmt.get(), packet.get()));
    }
  }

  /// A write error (full disk, I/O) names the file; avio buffers writes and keeps the first
  /// failure in pb->error, so that is checked too.
  void checkWrite(const char* what, int err) const {
    if (err >= 0 && fmt->pb != nullptr) err = fmt->pb->error;
    if (err < 0) {
      throw std::runtime_error("VideoEncoder: cannot write '" + tmp_path + "' (" + what +
                               "): " + av::errorText(err));
    }
  }

  /// The MP4 muxer context for the temporary file (nothing is opened yet).
  void openContainer() {
    AVFormatContext* raw_fmt = nullptr;
    check(avformat_alloc_output_context2(&raw_fmt, nullptr, "mp4", tmp_path.c_str()),
          "avformat_alloc_output_context2");
    fmt.reset(raw_fmt);
  }

  /// The container's one H.264 stream and its encoder, opened (libx264 if present).
  void openCodec(double fps, const VideoEncoder::Options& options) {
    const AVCodec* enc = avcodec_find_encoder_by_name("libx264");
    if (!enc) enc = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!enc) throw std::runtime_error("VideoEncoder: no H.264 encoder in this libavcodec");
    stream = avformat_new_stream(fmt.get(), nullptr);
    if (!stream) throw std::runtime_error("VideoEncoder: avformat_new_stream failed");
    codec.reset(avcodec_alloc_context3(enc));
    if (!codec) throw std::runtime_error("VideoEncoder: avcodec_alloc_context3 failed");
    AVCodecContext* c = codec.get();
    const AVRational rate = av_d2q(fps, 100000);
    configureCodec(c, rate, fps, options.threads);
    if (fmt->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (std::string(enc->name) == "libx264") {
      av_opt_set(c->priv_data, "preset", options.preset.c_str(), 0);
      av_opt_set(c->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
    }
    check(avcodec_open2(c, enc, nullptr), "avcodec_open2 (H.264)");
    check(avcodec_parameters_from_context(stream->codecpar, c), "avcodec_parameters_from_context");
    stream->time_base = c->time_base;
    stream->avg_frame_rate = rate;
  }

  /// yuv420p at `rate`, a key frame every 2 s; the colour tags of what the converter writes
  /// (limited range, BT.601 matrix) and of sRGB (BT.709 primaries and transfer).
  void configureCodec(AVCodecContext* c, AVRational rate, double fps, int threads) const {
    c->width = width;
    c->height = height;
    c->time_base = av_inv_q(rate);
    c->framerate = rate;
    c->pix_fmt = AV_PIX_FMT_YUV420P;
    c->gop_size = std::max(1, static_cast<int>(2.0 * fps));
    c->thread_count = threads;
    c->color_range = AVCOL_RANGE_MPEG;
    c->colorspace = AVCOL_SPC_SMPTE170M;
    c->color_primaries = AVCOL_PRI_BT709;
    c->color_trc = AVCOL_TRC_BT709;
  }

  /// Opens the temporary file and writes the MP4 header (+faststart: the moov goes to the front
  /// at the trailer).
  void writeHeader() {
    check(avio_open(&fmt->pb, tmp_path.c_str(), AVIO_FLAG_WRITE),
          ("avio_open '" + tmp_path + "'").c_str());
    AVDictionary* opts = nullptr;
    av_dict_set(&opts, "movflags", "+faststart", 0);
    const int hr = avformat_write_header(fmt.get(), &opts);
    av_dict_free(&opts);
    checkWrite("avformat_write_header", hr);
  }

  /// The reusable yuv420p frame and packet, and the RGBA -> yuv420p converter.
  void allocateFrame() {
    frame.reset(av_frame_alloc());
    packet.reset(av_packet_alloc());
    if (!frame || !packet) throw std::runtime_error("VideoEncoder: out of memory");
    frame->format = AV_PIX_FMT_YUV420P;
    frame->width = width;
    frame->height = height;
    check(av_frame_get_buffer(frame.get(), 0), "av_frame_get_buffer");
    converter.emplace(width, height);
  }
};

VideoEncoder::VideoEncoder(std::string path, int width_px, int height_px, double fps,
                           const Options& options)
    : impl_(std::make_unique<Impl>()) {
  checkArguments(path, width_px, height_px, fps);
  Impl& m = *impl_;
  m.path = std::move(path);
  m.tmp_path = m.path + ".tmp" + std::to_string(::getpid());  // unique per process
  m.tmp_guard.path = m.tmp_path;
  m.width = width_px;
  m.height = height_px;
  av_log_set_level(AV_LOG_ERROR);
  m.openContainer();
  m.openCodec(fps, options);
  m.writeHeader();
  m.allocateFrame();
}

VideoEncoder::~VideoEncoder() = default;  // Impl closes the file, then its guard removes it

void VideoEncoder::encode(const std::uint8_t* rgba) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("VideoEncoder: encode() after finish()");
  check(av_frame_make_writable(m.frame.get()), "av_frame_make_writable");
  m.converter->convert(rgba, m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts++;
  check(avcodec_send_frame(m.codec.get(), m.frame.get()), "avcodec_send_frame");
  m.drain();
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  check(avcodec_send_frame(m.codec.get(), nullptr), "avcodec_send_frame (flush)");
  m.drain();
  m.checkWrite("av_write_trailer", av_write_trailer(m.fmt.get()));
  m.checkWrite("avio_close", avio_closep(&m.fmt->pb));
  std::error_code ec;
  std::filesystem::rename(m.tmp_path, m.path, ec);
  if (ec) {
    throw std::runtime_error("VideoEncoder: cannot rename '" + m.tmp_path + "' to '" + m.path +
                             "': " + ec.message());
  }
  m.tmp_guard.renamed = true;
  m.finished = true;
}

int VideoEncoder::framesEncoded() const {
  return static_cast<int>(impl_->next_pts);
}
const std::string& VideoEncoder::path() const {
  return impl_->path;
}

}  // namespace slungsim
