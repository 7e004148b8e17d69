#pragma once

// private: the FFmpeg side of VideoWriter (libavformat, libavcodec, libswscale)

#include <cstdint>
#include <memory>
#include <string>

#include "bondsim/render/rgb_image.h"
#include "bondsim/render/video_writer.h"

namespace bondsim::render {

/// Everything the encoder needs to open its output.
struct VideoEncoderConfig {
  std::string outputFile;   ///< path FFmpeg writes to (may be a temporary name)
  std::string displayName;  ///< path named in error messages
  int width = 0;            ///< px of the frames passed in
  int height = 0;           ///< px of the frames passed in
  int fps = 0;              ///< frames per second (time base 1/fps)
  VideoSettings settings;   ///< quality and container options
};

/// One open H.264/MP4 output: RGB24 frames in, packets muxed into the file.
class VideoEncoder {
 public:
  /// Opens the file and the encoder and writes the header; throws std::runtime_error.
  explicit VideoEncoder(const VideoEncoderConfig& config);
  /// Frees everything; writes no trailer (call finish() for a complete file).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Converts one frame (config width x height) to yuv420p, encodes it with pts =
  /// its index and writes the packets that come out; throws std::runtime_error.
  void encode(const RgbImage& frame);
  /// Ends the current fragment of a fragmented file and flushes it to disk; throws
  /// std::runtime_error.
  void flushFragment();
  /// Drains the encoder, writes the trailer and closes the file; throws std::runtime_error.
  void finish();
  /// Frames encoded so far.
  std::int64_t frames() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Rounds a pixel count up to the next even number (yuv420p needs even sizes).
inline int evenSize(int pixels) {
  return pixels + (pixels & 1);
}

}  // namespace bondsim::render
