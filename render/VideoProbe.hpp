#pragma once
// Opens a video with libavformat and decodes every frame of its first video stream (tests and
// the CLI use it to check an MP4: frame count, size, codec, pixel format).

#include <string>
#include <vector>

namespace slungsim {

struct VideoProbe {
  int width_px = 0;
  int height_px = 0;
  int frames_decoded = 0;
  double fps = 0.0;                          ///< the stream's average frame rate
  int time_base_num = 0, time_base_den = 1;  ///< the stream's time base
  /// Every decoded frame's presentation timestamp in time-base units, in the order the decoder
  /// returns them (presentation order; libav's best_effort_timestamp).
  std::vector<long long> frame_pts;
  std::string codec_name;         ///< "h264"
  std::string pixel_format;       ///< "yuv420p"
  bool moov_before_mdat = false;  ///< faststart: the index precedes the media data

  /// Throws std::runtime_error if the file cannot be opened or decoded.
  static VideoProbe probe(const std::string& path);
};

}  // namespace slungsim
