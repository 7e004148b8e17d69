#include "video_encode_worker.h"

#include <utility>

namespace bondsim::render {

VideoEncodeWorker::VideoEncodeWorker(VideoEncoder& encoder, int capacity)
    : encoder_(encoder), capacity_(static_cast<std::size_t>(capacity > 0 ? capacity : 1)) {
  thread_ = std::thread([this] { run(); });
}

VideoEncodeWorker::~VideoEncodeWorker() {
  stop();
}

void VideoEncodeWorker::push(RgbImage frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return error_ || queue_.size() < capacity_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(frame));
  changed_.notify_all();
}

void VideoEncodeWorker::drain() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return error_ || queue_.empty(); });
  if (error_) std::rethrow_exception(error_);
}

void VideoEncodeWorker::finish() {
  stop();
  if (error_) std::rethrow_exception(error_);
}

void VideoEncodeWorker::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void VideoEncodeWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping and drained
    // encode outside the lock; the frame stays queued so the queue bounds memory
    const RgbImage& frame = queue_.front();
    lock.unlock();
    std::exception_ptr failure;
    try {
      encoder_.encode(frame);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    queue_.pop_front();
    if (failure) {
      error_ = failure;
      queue_.clear();
      changed_.notify_all();
      return;
    }
    changed_.notify_all();
  }
}

}  // namespace bondsim::render
