#pragma once
// H.264 (libx264 through libavcodec) in an MP4 (libavformat): yuv420p, +faststart, constant
// frame rate. The file is written as PATH.tmp<pid> (unique per process, so two renders into one
// folder do not share it) and renamed to PATH by finish(); destroying an
// unfinished encoder deletes the temporary, so a killed or failed render never leaves a
// truncated MP4 under the final name.

#include <cstdint>
#include <memory>
#include <string>

namespace slungsim {

/// RGBA (rows top to bottom, `rgba_stride` bytes apart) to 8-bit yuv420p: BT.601 matrix, limited
/// range (what VideoEncoder tags the stream with). The filter is libswscale's SWS_BILINEAR one
/// for this conversion (the converter VideoEncoder used before): luma per pixel; chroma from the
/// mean of each horizontal pixel pair, filtered vertically with the tent 1/8, 3/8, 3/8, 1/8 over
/// the rows 2k-1 .. 2k+2 (edge rows repeated), i.e. sited between rows 2k and 2k+1. Fixed point
/// with 2^-15 coefficients, rounded once: within 1 of libswscale's output in every sample (it
/// rounds to 15 bits between its passes), in 1/3 of its time (0.7 vs 2.1 ms CPU a 720p frame).
/// width_px and height_px even.
void rgbaToYuv420p(const std::uint8_t* rgba, int rgba_stride, int width_px, int height_px,
                   std::uint8_t* y, int y_stride, std::uint8_t* u, int u_stride, std::uint8_t* v,
                   int v_stride);

class VideoEncoder {
 public:
  struct Options {
    std::string preset = "veryfast";
    int crf = 20;
    int threads = 2;  ///< 0 = libav's choice
  };
  /// width_px and height_px must be even; throws std::invalid_argument / std::runtime_error.
  VideoEncoder(std::string path, int width_px, int height_px, double fps, const Options& options);
  VideoEncoder(std::string path, int width_px, int height_px, double fps)
      : VideoEncoder(std::move(path), width_px, height_px, fps, Options{}) {}
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Encodes one RGBA frame, rows top to bottom (width_px * height_px * 4 bytes).
  void encode(const std::uint8_t* rgba);
  /// Flushes the encoder, writes the trailer (moov moved to the front) and renames into place.
  void finish();
  int framesEncoded() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slungsim
