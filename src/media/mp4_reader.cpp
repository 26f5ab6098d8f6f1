#include "media/mp4_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "media/libav_raii.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::media {
namespace {

int sws_colorspace(AVColorSpace space) {
  switch (space) {
    case AVCOL_SPC_BT709:
      return SWS_CS_ITU709;
    case AVCOL_SPC_FCC:
      return SWS_CS_FCC;
    case AVCOL_SPC_SMPTE240M:
      return SWS_CS_SMPTE240M;
    case AVCOL_SPC_BT2020_NCL:
    case AVCOL_SPC_BT2020_CL:
      return SWS_CS_BT2020;
    default:
      return SWS_CS_DEFAULT;  // BT.601, as libswscale assumes for untagged video
  }
}

bool full_range(const AVFrame& frame) {
  const auto f = static_cast<AVPixelFormat>(frame.format);
  return frame.color_range == AVCOL_RANGE_JPEG || f == AV_PIX_FMT_YUVJ420P ||
         f == AV_PIX_FMT_YUVJ422P || f == AV_PIX_FMT_YUVJ444P;
}

Image to_rgba(const AVFrame& frame, const std::string& name) {
  av::SwsPtr sws(sws_getContext(frame.width, frame.height, static_cast<AVPixelFormat>(frame.format),
                                frame.width, frame.height, AV_PIX_FMT_RGBA,
                                SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr,
                                nullptr, nullptr));
  if (!sws) throw InputError(name + ": cannot convert its pixel format to RGBA");
  const int* coefficients = sws_getCoefficients(sws_colorspace(frame.colorspace));
  sws_setColorspaceDetails(sws.get(), coefficients, full_range(frame) ? 1 : 0, coefficients, 1, 0,
                           1 << 16, 1 << 16);
  Image image(frame.width, frame.height);
  std::uint8_t* dst[1] = {image.rgba.data()};
  const int dst_stride[1] = {frame.width * 4};
  sws_scale(sws.get(), frame.data, frame.linesize, 0, frame.height, dst, dst_stride);
  return image;
}

// One video file open for reading: its demuxer, best video stream and decoder.
class Video {
 public:
  explicit Video(const std::filesystem::path& path) : name_(path.string()) {
    AVFormatContext* raw = nullptr;
    require_regular_input_file(path, "video");  // libavformat would wait on a FIFO for ever
    if (const int e = avformat_open_input(&raw, name_.c_str(), nullptr, nullptr); e < 0)
      throw InputError(name_ + ": cannot open the video: " + av::error_text(e));
    format_.reset(raw);
    if (const int e = avformat_find_stream_info(format_.get(), nullptr); e < 0)
      throw InputError(name_ + ": cannot read the video's streams: " + av::error_text(e));
    index_ = av_find_best_stream(format_.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index_ < 0) throw InputError(name_ + ": holds no video stream");
    stream_ = format_->streams[index_];
    const AVCodec* decoder = avcodec_find_decoder(stream_->codecpar->codec_id);
    if (!decoder) throw InputError(name_ + ": no decoder for its video codec");
    codec_.reset(avcodec_alloc_context3(decoder));
    if (!codec_) throw RuntimeError(name_ + ": cannot allocate a decoder");
    if (const int e = avcodec_parameters_to_context(codec_.get(), stream_->codecpar); e < 0)
      throw InputError(name_ + ": bad decoder parameters: " + av::error_text(e));
    codec_->thread_count = 1;  // files are decoded in parallel, one thread each
    if (const int e = avcodec_open2(codec_.get(), decoder, nullptr); e < 0)
      throw InputError(name_ + ": cannot open the decoder: " + av::error_text(e));
  }

  const std::string& name() const { return name_; }
  std::int64_t listed_frames() const { return stream_->nb_frames; }

  // The timestamps of every packet of the stream in file order (pts, else dts; AV_NOPTS_VALUE
  // where it has neither), read without decoding. Throws InputError for a packet cut short or
  // a read error: a truncated file.
  std::vector<std::int64_t> packet_times() {
    std::vector<std::int64_t> times;
    for (;;) {
      const int r = av_read_frame(format_.get(), packet_.get());
      if (r == AVERROR_EOF) break;
      if (r < 0)
        throw InputError(at("truncated or corrupt: packet {} of {} cannot be read: {}",
                            times.size(), listed_frames(), av::error_text(r)));
      if (packet_->stream_index == index_) {
        if (packet_->flags & AV_PKT_FLAG_CORRUPT) {
          av_packet_unref(packet_.get());
          throw InputError(at("truncated or corrupt: packet {} of {} is cut short", times.size(),
                              listed_frames()));
        }
        times.push_back(packet_->pts != AV_NOPTS_VALUE ? packet_->pts : packet_->dts);
      }
      av_packet_unref(packet_.get());
    }
    return times;
  }

  // The frame shown at `time` (stream time base), decoded from the keyframe at or before it;
  // nullopt when the decoder does not show it (then the caller decodes in order). `index` is
  // its display index, for messages.
  std::optional<Image> frame_at(std::int64_t time, std::int64_t index) {
    if (av_seek_frame(format_.get(), index_, time, AVSEEK_FLAG_BACKWARD) < 0) return std::nullopt;
    avcodec_flush_buffers(codec_.get());
    bool draining = false;
    for (;;) {
      for (;;) {
        const int got = avcodec_receive_frame(codec_.get(), frame_.get());
        if (got == AVERROR(EAGAIN)) break;
        if (got == AVERROR_EOF) return std::nullopt;
        if (got < 0) throw does_not_decode(index, got);
        const std::int64_t shown = frame_->best_effort_timestamp;
        std::optional<Image> image;
        if (shown == time) image = to_rgba(*frame_, name_);
        av_frame_unref(frame_.get());
        if (image) return image;
        if (shown > time) return std::nullopt;  // passed it: display order is increasing
      }
      if (draining) return std::nullopt;
      if (!next_packet()) {
        avcodec_send_packet(codec_.get(), nullptr);
        draining = true;
        continue;
      }
      const int sent = avcodec_send_packet(codec_.get(), packet_.get());
      av_packet_unref(packet_.get());
      if (sent < 0 && sent != AVERROR(EAGAIN)) throw does_not_decode(index, sent);
    }
  }

  // Every frame in order from the start, keeping those in `wanted`; throws when fewer than `n`
  // decode.
  std::vector<VideoFrame> decode_in_order(const std::vector<std::int64_t>& wanted, std::int64_t n) {
    if (const int e = av_seek_frame(format_.get(), index_, 0, AVSEEK_FLAG_BACKWARD); e < 0)
      throw InputError(name_ + ": cannot go back to the first frame: " + av::error_text(e));
    avcodec_flush_buffers(codec_.get());
    std::vector<VideoFrame> out;
    std::int64_t decoded = 0;
    auto receive = [&] {  // true once frame n - 1 is in
      for (;;) {
        const int got = avcodec_receive_frame(codec_.get(), frame_.get());
        if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return false;
        if (got < 0) throw does_not_decode(decoded, got);
        if (std::find(wanted.begin(), wanted.end(), decoded) != wanted.end())
          out.push_back({decoded, to_rgba(*frame_, name_)});
        av_frame_unref(frame_.get());
        if (++decoded == n) return true;
      }
    };
    bool done = false;
    while (!done && next_packet()) {
      const int sent = avcodec_send_packet(codec_.get(), packet_.get());
      av_packet_unref(packet_.get());
      if (sent < 0 && sent != AVERROR(EAGAIN)) throw does_not_decode(decoded, sent);
      done = receive();
    }
    if (!done) {
      avcodec_send_packet(codec_.get(), nullptr);  // drain
      done = receive();
    }
    if (decoded < n)
      throw InputError(at("truncated or corrupt: {} frames, {} decoded", n, decoded));
    return out;
  }

  void set_frame_count(std::int64_t n) { frames_ = n; }

 private:
  // The next packet of the stream into packet_; false at the end.
  bool next_packet() {
    while (av_read_frame(format_.get(), packet_.get()) >= 0) {
      if (packet_->stream_index == index_) return true;
      av_packet_unref(packet_.get());
    }
    return false;
  }
  InputError does_not_decode(std::int64_t index, int error) const {
    return InputError(at("truncated or corrupt: frame {} of {} does not decode: {}", index, frames_,
                         av::error_text(error)));
  }
  // "<file>: " + fmt::format(text, args...).
  template <typename... Args>
  std::string at(fmt::format_string<Args...> text, Args&&... args) const {
    return name_ + ": " + fmt::format(text, std::forward<Args>(args)...);
  }

  std::string name_;
  av::InputFormatPtr format_;
  int index_ = -1;
  AVStream* stream_ = nullptr;
  av::CodecContextPtr codec_;
  av::PacketPtr packet_{av_packet_alloc()};
  av::FramePtr frame_{av_frame_alloc()};
  std::int64_t frames_ = 0;
};

}  // namespace

std::vector<VideoFrame> first_middle_last_frames(const std::filesystem::path& path,
                                                 FrameAccess access) {
  Video video(path);
  const std::vector<std::int64_t> times = video.packet_times();
  const auto n = static_cast<std::int64_t>(times.size());
  video.set_frame_count(n);
  if (video.listed_frames() > n)
    throw InputError(video.name() + ": truncated or corrupt: the container lists " +
                     std::to_string(video.listed_frames()) + " frames, " + std::to_string(n) +
                     " are in the file");
  if (n == 0) throw InputError(video.name() + ": the video has no frames");
  std::vector<std::int64_t> wanted = {0, (n - 1) / 2, n - 1};
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());

  // Display order is timestamp order; seeking needs every timestamp known and distinct.
  std::vector<std::int64_t> shown = times;
  std::sort(shown.begin(), shown.end());
  const bool seekable = access == FrameAccess::Seek && shown.front() != AV_NOPTS_VALUE &&
                        std::adjacent_find(shown.begin(), shown.end()) == shown.end();
  std::vector<VideoFrame> out;
  for (const std::int64_t k : wanted) {
    std::optional<Image> image;
    if (seekable) image = video.frame_at(shown[static_cast<std::size_t>(k)], k);
    if (!image) return video.decode_in_order(wanted, n);  // from the start, every frame
    out.push_back({k, std::move(*image)});
  }
  return out;
}

}  // namespace toptrace::media
