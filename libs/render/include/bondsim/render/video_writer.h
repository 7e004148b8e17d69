#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "bondsim/render/rgb_image.h"

namespace bondsim::render {

/// How a video is encoded (H.264 through libx264, yuv420p, in an MP4 file).
struct VideoSettings {
  int crf = 20;  ///< constant rate factor 0-51, lower is better; used when bitrate is 0
  std::string preset = "veryfast";  ///< libx264 speed preset, "ultrafast" ... "placebo"
  std::int64_t bitrate = 0;         ///< average bit rate in bit/s; > 0 replaces the CRF
  int keyframeInterval = 0;         ///< frames between keyframes; 0 means one per second (fps)
  bool fragmented = false;  ///< fragmented MP4 (frag_keyframe+empty_moov): readable after a SIGKILL
  bool zeroLatency = false;  ///< libx264 tune "zerolatency": no B-frames or look-ahead, so each
                             ///< frame leaves the encoder at once and flush() puts all in the file
  int queueFrames =
      4;  ///< > 0: encode on a worker thread, at most this many frames queued; 0: inline
};

/// Writes RGB frames to an H.264 MP4 file. Frame k is shown at k / fps seconds,
/// whatever the wall clock did while the frames arrived. Odd frame sizes are
/// padded to even ones (yuv420p needs them) by repeating the last column/row.
/// Not thread-safe: feed one writer from one thread.
class VideoWriter {
 public:
  /// A writer with no file open.
  VideoWriter();
  /// Closes the file (see close()); errors are reported on stderr, never thrown.
  ~VideoWriter();
  /// Moves the open file, if any, to the new writer.
  VideoWriter(VideoWriter&& other) noexcept;
  /// Closes this writer's file, then takes over the other's.
  VideoWriter& operator=(VideoWriter&& other) noexcept;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Opens `file` for frames of width x height pixels at fps frames per second.
  /// Throws std::invalid_argument for a bad size, fps, CRF or preset,
  /// std::runtime_error (FFmpeg's reason and the file name) when the file or
  /// encoder cannot be opened, std::logic_error when a file is already open.
  void open(const std::filesystem::path& file, int width, int height, int fps,
            const VideoSettings& settings = {});
  /// Appends one frame; it must be width x height. Throws std::invalid_argument on
  /// a size mismatch, std::runtime_error on an encoder or file error.
  void addFrame(const RgbImage& frame);
  /// Appends one frame, taking over its pixels (saves a copy with a worker thread).
  void addFrame(RgbImage&& frame);
  /// Fragmented files only: waits for the queued frames, ends the current fragment and flushes
  /// the file, so that the file on disk plays every frame the encoder has given out (with
  /// zeroLatency: every frame added). The file stays open for more frames. Does nothing when no
  /// file is open; throws std::logic_error for a non-fragmented file, std::runtime_error on an
  /// encoder or file error.
  void flush();
  /// Flushes the encoder, writes the index and closes the file; does nothing when
  /// no file is open. Throws std::runtime_error on failure (the writer is closed anyway).
  void close();

  /// True between open() and close().
  bool isOpen() const;
  /// Frames accepted by addFrame() since open(); all of them are in the file after close().
  std::int64_t framesWritten() const;
  /// The file being written (empty when none is open).
  const std::filesystem::path& file() const;
  /// Width in pixels of the frames addFrame() takes.
  int width() const;
  /// Height in pixels of the frames addFrame() takes.
  int height() const;
  /// Width in pixels in the file (width rounded up to even).
  int encodedWidth() const;
  /// Height in pixels in the file (height rounded up to even).
  int encodedHeight() const;
  /// Frames per second.
  int fps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondsim::render
