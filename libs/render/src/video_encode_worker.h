#pragma once

// private: runs a VideoEncoder on its own thread behind a bounded frame queue

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "bondsim/render/rgb_image.h"
#include "video_encoder.h"

namespace bondsim::render {

/// Feeds frames to an encoder from a worker thread; the caller blocks only when
/// `capacity` frames are already waiting. The first encoder error stops the
/// worker and is rethrown by the next push() or finish().
class VideoEncodeWorker {
 public:
  /// Starts the thread; the encoder must outlive the worker.
  VideoEncodeWorker(VideoEncoder& encoder, int capacity);
  /// Encodes what is still queued, then stops the thread (never throws).
  ~VideoEncodeWorker();
  VideoEncodeWorker(const VideoEncodeWorker&) = delete;
  VideoEncodeWorker& operator=(const VideoEncodeWorker&) = delete;

  /// Queues one frame, waiting while the queue is full; rethrows a worker error.
  void push(RgbImage frame);
  /// Waits until every queued frame is encoded; the thread keeps running. Rethrows a worker error.
  void drain();
  /// Waits until every queued frame is encoded and stops the thread; rethrows a worker error.
  void finish();

 private:
  void run();
  void stop();

  VideoEncoder& encoder_;
  const std::size_t capacity_;  // frames
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<RgbImage> queue_;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace bondsim::render
