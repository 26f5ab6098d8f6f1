#pragma once
// Owning handles for libav* objects and error text from av_strerror. Internal to media (and
// its tests): only .cpp files include this, so libav headers stay out of public headers.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <string>

#include "util/error.hpp"

namespace toptrace::media::av {

struct OutputFormatDeleter {
  void operator()(AVFormatContext* c) const noexcept {
    if (c->pb && c->oformat && !(c->oformat->flags & AVFMT_NOFILE)) avio_closep(&c->pb);
    avformat_free_context(c);
  }
};
struct InputFormatDeleter {
  void operator()(AVFormatContext* c) const noexcept { avformat_close_input(&c); }
};
struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const noexcept { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const noexcept { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const noexcept { av_packet_free(&p); }
};
struct SwsDeleter {
  void operator()(SwsContext* s) const noexcept { sws_freeContext(s); }
};

using OutputFormatPtr = std::unique_ptr<AVFormatContext, OutputFormatDeleter>;
using InputFormatPtr = std::unique_ptr<AVFormatContext, InputFormatDeleter>;
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;
using SwsPtr = std::unique_ptr<SwsContext, SwsDeleter>;

// "Resource temporarily unavailable", "No space left on device", ... for a libav error code.
inline std::string error_text(int error) {
  char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
  if (av_strerror(error, buffer, sizeof buffer) < 0) return "libav error " + std::to_string(error);
  return buffer;
}

// Throws RuntimeError("<what>: <av_strerror text>") when `result` is a libav error (< 0).
inline int check(int result, const std::string& what) {
  if (result < 0) throw RuntimeError(what + ": " + error_text(result));
  return result;
}

}  // namespace toptrace::media::av
