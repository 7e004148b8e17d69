#include "video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace bondsim::render {
namespace {

std::string avErrorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  if (av_strerror(code, text, sizeof text) < 0) return "FFmpeg error " + std::to_string(code);
  return text;
}

// x264 and the MP4 muxer print statistics at info level; keep warnings and errors only
void quietInfoLogging() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);
  });
}

}  // namespace

struct VideoEncoder::State {
  std::string name;  // file named in errors
  int width = 0;     // px, frames passed in
  int height = 0;    // px, frames passed in
  int encodedWidth = 0;
  int encodedHeight = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  std::vector<std::uint8_t> padded;  // rgb24 at the encoded size, used for odd sizes
  std::int64_t frames = 0;
  bool fileOpen = false;

  ~State() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (fileOpen) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  void check(int code, const std::string& what) const {
    if (code < 0) throw std::runtime_error(name + ": " + what + ": " + avErrorText(code));
  }

  // sends one frame (nullptr: flush) and writes every packet the encoder returns
  void send(const AVFrame* input) {
    const std::string what = input != nullptr ? "cannot encode frame " + std::to_string(input->pts)
                                              : std::string("cannot flush the encoder");
    check(avcodec_send_frame(codec, input), what);
    for (;;) {
      const int rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      check(rc, what);
      packet->stream_index = stream->index;
      if (packet->duration == 0) packet->duration = 1;  // one frame, in the codec's 1/fps
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      check(av_interleaved_write_frame(format, packet), "cannot write a video packet");
    }
  }

  // copies an odd-sized frame into the even-sized buffer, repeating the last column and row
  const std::uint8_t* pad(const RgbImage& image) {
    const std::size_t inRow = static_cast<std::size_t>(width) * 3;
    const std::size_t outRow = static_cast<std::size_t>(encodedWidth) * 3;
    for (int y = 0; y < encodedHeight; ++y) {
      const std::uint8_t* src = image.bytes().data() + std::min(y, height - 1) * inRow;
      std::uint8_t* dst = padded.data() + y * outRow;
      std::copy_n(src, inRow, dst);
      if (encodedWidth != width) std::copy_n(src + inRow - 3, 3, dst + inRow);
    }
    return padded.data();
  }
};

VideoEncoder::VideoEncoder(const VideoEncoderConfig& config) : state_(std::make_unique<State>()) {
  quietInfoLogging();
  State& s = *state_;
  s.name = config.displayName;
  s.width = config.width;
  s.height = config.height;
  s.encodedWidth = evenSize(config.width);
  s.encodedHeight = evenSize(config.height);
  const VideoSettings& settings = config.settings;

  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (h264 == nullptr) {
    throw std::runtime_error(s.name + ": this FFmpeg has no libx264 H.264 encoder");
  }
  s.check(avformat_alloc_output_context2(&s.format, nullptr, "mp4", config.outputFile.c_str()),
          "cannot set up the MP4 muxer");
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(h264);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (s.stream == nullptr || s.codec == nullptr || s.frame == nullptr || s.packet == nullptr) {
    throw std::runtime_error(s.name + ": out of memory setting up the video encoder");
  }

  // encoder: h.264 yuv420p, pts counted in frames
  AVCodecContext* c = s.codec;
  c->width = s.encodedWidth;
  c->height = s.encodedHeight;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, config.fps};
  c->framerate = AVRational{config.fps, 1};
  c->sample_aspect_ratio = AVRational{1, 1};
  c->gop_size = settings.keyframeInterval > 0 ? settings.keyframeInterval : config.fps;
  // swscale converts with the BT.601 matrix into limited range; say so in the stream
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_range = AVCOL_RANGE_MPEG;
  if ((s.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codecOptions = nullptr;
  av_dict_set(&codecOptions, "preset", settings.preset.c_str(), 0);
  if (settings.zeroLatency) av_dict_set(&codecOptions, "tune", "zerolatency", 0);
  if (settings.bitrate > 0) {
    c->bit_rate = settings.bitrate;
  } else {
    av_dict_set(&codecOptions, "crf", std::to_string(settings.crf).c_str(), 0);
  }
  const int opened = avcodec_open2(c, h264, &codecOptions);
  av_dict_free(&codecOptions);
  s.check(opened, "cannot open the libx264 encoder");
  s.check(avcodec_parameters_from_context(s.stream->codecpar, c), "cannot set the stream format");
  s.stream->time_base = c->time_base;
  s.stream->avg_frame_rate = c->framerate;

  // container: moov at the front, or fragments that survive a crash
  s.check(avio_open(&s.format->pb, config.outputFile.c_str(), AVIO_FLAG_WRITE),
          "cannot open for writing");
  s.fileOpen = true;
  AVDictionary* muxOptions = nullptr;
  if (settings.fragmented) {
    av_dict_set(&muxOptions, "movflags", "+frag_keyframe+empty_moov+default_base_moof", 0);
    s.format->flush_packets = 1;  // each fragment reaches the file at once
  } else {
    av_dict_set(&muxOptions, "movflags", "+faststart", 0);
  }
  const int header = avformat_write_header(s.format, &muxOptions);
  av_dict_free(&muxOptions);
  s.check(header, "cannot write the MP4 header");

  // one reusable yuv frame and the rgb24 -> yuv420p converter
  s.frame->format = c->pix_fmt;
  s.frame->width = c->width;
  s.frame->height = c->height;
  s.check(av_frame_get_buffer(s.frame, 0), "cannot allocate a video frame");
  // no SWS_ACCURATE_RND: it disables swscale's SIMD rgb24 -> yuv420p path, which was about
  // 1.5 times slower at 1280x720 for a rounding difference far below the encoder's own error
  s.scaler = sws_getContext(c->width, c->height, AV_PIX_FMT_RGB24, c->width, c->height,
                            AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (s.scaler == nullptr) {
    throw std::runtime_error(s.name + ": cannot set up the RGB to yuv420p conversion");
  }
  if (s.encodedWidth != s.width || s.encodedHeight != s.height) {
    s.padded.resize(static_cast<std::size_t>(s.encodedWidth) * s.encodedHeight * 3);
  }
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::encode(const RgbImage& image) {
  State& s = *state_;
  const std::uint8_t* rgb = s.padded.empty() ? image.bytes().data() : s.pad(image);
  const int stride = s.encodedWidth * 3;
  s.check(av_frame_make_writable(s.frame), "cannot reuse the video frame");
  const int rows =
      sws_scale(s.scaler, &rgb, &stride, 0, s.encodedHeight, s.frame->data, s.frame->linesize);
  if (rows != s.encodedHeight) {
    throw std::runtime_error(s.name + ": RGB to yuv420p conversion failed on frame " +
                             std::to_string(s.frames));
  }
  s.frame->pts = s.frames;
  s.send(s.frame);
  ++s.frames;
}

void VideoEncoder::flushFragment() {
  State& s = *state_;
  // a null packet asks the fragmenting muxer to write out the fragment it holds
  s.check(av_write_frame(s.format, nullptr), "cannot write a video fragment");
  avio_flush(s.format->pb);
  s.check(s.format->pb->error, "cannot flush the file");
}

void VideoEncoder::finish() {
  State& s = *state_;
  s.send(nullptr);
  s.check(av_write_trailer(s.format), "cannot write the MP4 index");
  s.fileOpen = false;
  s.check(avio_closep(&s.format->pb), "cannot close the file");
}

std::int64_t VideoEncoder::frames() const {
  return state_->frames;
}

}  // namespace bondsim::render
