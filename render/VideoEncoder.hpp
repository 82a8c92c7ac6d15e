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

class VideoEncoder {
 public:
  struct Options {
    std::string preset = "veryfast";
    int crf = 20;
    /// x264 threads; 0 = libav's choice. 1: x264 encodes on the calling thread (FrameWorker's),
    /// the renderer has the other core; frame threads cost 7 % more CPU a frame for the same
    /// output (bench/render_bench, README "720p video").
    int threads = 1;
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
