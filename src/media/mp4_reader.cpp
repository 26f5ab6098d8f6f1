#include "media/mp4_reader.hpp"

#include <algorithm>
#include <string>

#include "media/libav_raii.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

// An opened file and its best video stream.
struct Demuxer {
  av::InputFormatPtr format;
  int stream = -1;
};

Demuxer open_video(const std::filesystem::path& path) {
  const std::string name = path.string();
  AVFormatContext* raw = nullptr;
  if (const int e = avformat_open_input(&raw, name.c_str(), nullptr, nullptr); e < 0)
    throw InputError(name + ": cannot open the video: " + av::error_text(e));
  Demuxer d{av::InputFormatPtr(raw), -1};
  if (const int e = avformat_find_stream_info(d.format.get(), nullptr); e < 0)
    throw InputError(name + ": cannot read the video's streams: " + av::error_text(e));
  d.stream = av_find_best_stream(d.format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (d.stream < 0) throw InputError(name + ": holds no video stream");
  return d;
}

// The stream's frames as the packets count them (for containers that list none).
std::int64_t count_packets(const std::filesystem::path& path) {
  Demuxer d = open_video(path);
  av::PacketPtr packet(av_packet_alloc());
  std::int64_t n = 0;
  while (av_read_frame(d.format.get(), packet.get()) >= 0) {
    if (packet->stream_index == d.stream) ++n;
    av_packet_unref(packet.get());
  }
  return n;
}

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

}  // namespace

std::vector<VideoFrame> first_middle_last_frames(const std::filesystem::path& path) {
  const std::string name = path.string();
  Demuxer d = open_video(path);
  AVStream* stream = d.format->streams[d.stream];
  const std::int64_t n = stream->nb_frames > 0 ? stream->nb_frames : count_packets(path);
  if (n <= 0) throw InputError(name + ": the video has no frames");
  std::vector<std::int64_t> wanted = {0, (n - 1) / 2, n - 1};
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());

  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!decoder) throw InputError(name + ": no decoder for its video codec");
  av::CodecContextPtr codec(avcodec_alloc_context3(decoder));
  if (!codec) throw RuntimeError(name + ": cannot allocate a decoder");
  if (const int e = avcodec_parameters_to_context(codec.get(), stream->codecpar); e < 0)
    throw InputError(name + ": bad decoder parameters: " + av::error_text(e));
  codec->thread_count = 1;  // files are decoded in parallel, one thread each
  if (const int e = avcodec_open2(codec.get(), decoder, nullptr); e < 0)
    throw InputError(name + ": cannot open the decoder: " + av::error_text(e));

  std::vector<VideoFrame> out;
  std::int64_t decoded = 0;
  auto corrupt = [&](int error) {
    return InputError(name + ": truncated or corrupt: frame " + std::to_string(decoded) + " of " +
                      std::to_string(n) + " does not decode: " + av::error_text(error));
  };
  av::PacketPtr packet(av_packet_alloc());
  av::FramePtr frame(av_frame_alloc());
  // Takes every frame the decoder has ready; true once the last wanted frame is in.
  auto receive = [&] {
    for (;;) {
      const int got = avcodec_receive_frame(codec.get(), frame.get());
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return false;
      if (got < 0) throw corrupt(got);
      if (std::find(wanted.begin(), wanted.end(), decoded) != wanted.end())
        out.push_back({decoded, to_rgba(*frame, name)});
      av_frame_unref(frame.get());
      if (++decoded == n) return true;
    }
  };
  bool done = false;
  while (!done && av_read_frame(d.format.get(), packet.get()) >= 0) {
    if (packet->stream_index == d.stream) {
      const int sent = avcodec_send_packet(codec.get(), packet.get());
      if (sent < 0 && sent != AVERROR(EAGAIN)) {
        av_packet_unref(packet.get());
        throw corrupt(sent);
      }
    }
    av_packet_unref(packet.get());
    done = receive();
  }
  if (!done) {
    avcodec_send_packet(codec.get(), nullptr);  // drain
    done = receive();
  }
  if (decoded < n)
    throw InputError(name + ": truncated or corrupt: the container lists " + std::to_string(n) +
                     " frames, " + std::to_string(decoded) + " decoded");
  return out;
}

}  // namespace toptrace::media
