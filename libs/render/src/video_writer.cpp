#include "bondsim/render/video_writer.h"

#include <cstdio>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "bondsim/files/output_path.h"
#include "video_encode_worker.h"
#include "video_encoder.h"
#include "video_file_sync.h"
#include "video_settings_check.h"

namespace bondsim::render {

namespace fs = std::filesystem;

struct VideoWriter::Impl {
  fs::path file;         // what the caller asked for
  fs::path writingFile;  // where FFmpeg writes: file + ".part" until close, or file if fragmented
  int width = 0;         // px
  int height = 0;        // px
  int fps = 0;
  bool fragmented = false;
  std::int64_t frames = 0;
  std::unique_ptr<VideoEncoder> encoder;
  std::unique_ptr<VideoEncodeWorker> worker;

  bool isOpen() const { return encoder != nullptr; }

  void reset() {
    worker.reset();
    encoder.reset();
    file.clear();
    writingFile.clear();
    width = height = fps = 0;
    fragmented = false;
  }

  void close() {
    if (!isOpen()) return;
    const std::string name = file.string();
    try {
      if (worker) worker->finish();
      worker.reset();
      encoder->finish();
      encoder.reset();
      syncFile(writingFile, name);
      if (writingFile != file) {
        std::error_code ec;
        fs::rename(writingFile, file, ec);
        if (ec) {
          throw std::runtime_error(name + ": cannot move the finished video from " +
                                   writingFile.string() + ": " + ec.message());
        }
      }
      syncFolder(file);
    } catch (...) {
      // an incomplete non-fragmented file cannot be played: do not leave it behind
      const bool temporary = writingFile != file;
      const fs::path leftover = writingFile;
      reset();
      std::error_code ignored;
      if (temporary) fs::remove(leftover, ignored);
      throw;
    }
    reset();
  }
};

VideoWriter::VideoWriter() : impl_(std::make_unique<Impl>()) {}

VideoWriter::~VideoWriter() {
  try {
    if (impl_) impl_->close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "VideoWriter: %s\n", e.what());
  }
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept = default;

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    try {
      if (impl_) impl_->close();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "VideoWriter: %s\n", e.what());
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void VideoWriter::open(const fs::path& file, int width, int height, int fps,
                       const VideoSettings& settings) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  if (impl_->isOpen()) {
    throw std::logic_error("VideoWriter::open: " + impl_->file.string() +
                           " is still open; close it first");
  }
  const std::string name = file.string();
  checkVideoSettings(name, width, height, fps, settings);
  // a link is followed; a directory, FIFO or device is refused (naming the user's path)
  const fs::path target = files::resolveOutputPath(file);
  const fs::path writing = settings.fragmented ? target : fs::path(target.string() + ".part");
  std::error_code stale;
  if (writing != target) fs::remove(writing, stale);  // a link left there is not written through
  VideoEncoderConfig config;
  config.outputFile = "file:" + writing.string();  // no protocol guessing from a ':' in the name
  config.displayName = name;
  config.width = width;
  config.height = height;
  config.fps = fps;
  config.settings = settings;
  try {
    impl_->encoder = std::make_unique<VideoEncoder>(config);
    if (settings.queueFrames > 0) {
      impl_->worker = std::make_unique<VideoEncodeWorker>(*impl_->encoder, settings.queueFrames);
    }
  } catch (...) {
    impl_->reset();
    std::error_code ignored;
    if (!settings.fragmented) fs::remove(writing, ignored);
    throw;
  }
  impl_->file = target;
  impl_->writingFile = writing;
  impl_->width = width;
  impl_->height = height;
  impl_->fps = fps;
  impl_->fragmented = settings.fragmented;
  impl_->frames = 0;
}

void VideoWriter::addFrame(const RgbImage& frame) {
  addFrame(RgbImage(frame));
}

void VideoWriter::addFrame(RgbImage&& frame) {
  if (!impl_ || !impl_->isOpen()) {
    throw std::logic_error("VideoWriter::addFrame: no video file is open");
  }
  Impl& s = *impl_;
  if (frame.width() != s.width || frame.height() != s.height) {
    throw std::invalid_argument(s.file.string() + ": frame " + std::to_string(s.frames) + " is " +
                                std::to_string(frame.width()) + "x" +
                                std::to_string(frame.height()) + " pixels, the video is " +
                                std::to_string(s.width) + "x" + std::to_string(s.height));
  }
  if (s.worker) {
    s.worker->push(std::move(frame));
  } else {
    s.encoder->encode(frame);
  }
  ++s.frames;
}

void VideoWriter::flush() {
  if (!impl_ || !impl_->isOpen()) return;
  Impl& s = *impl_;
  if (!s.fragmented) {
    throw std::logic_error("VideoWriter::flush: " + s.file.string() +
                           " is not fragmented; only close() completes it");
  }
  // the worker is idle once drained, so the encoder is ours to use here
  if (s.worker) s.worker->drain();
  s.encoder->flushFragment();
}

void VideoWriter::close() {
  if (impl_) impl_->close();
}

bool VideoWriter::isOpen() const {
  return impl_ && impl_->isOpen();
}

std::int64_t VideoWriter::framesWritten() const {
  return impl_ ? impl_->frames : 0;
}

const fs::path& VideoWriter::file() const {
  static const fs::path none;
  return impl_ ? impl_->file : none;
}

int VideoWriter::width() const {
  return impl_ ? impl_->width : 0;
}

int VideoWriter::height() const {
  return impl_ ? impl_->height : 0;
}

int VideoWriter::encodedWidth() const {
  return evenSize(width());
}

int VideoWriter::encodedHeight() const {
  return evenSize(height());
}

int VideoWriter::fps() const {
  return impl_ ? impl_->fps : 0;
}

}  // namespace bondsim::render
