#include "mp4_probe.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "media/libav_raii.hpp"
#include "media/mp4_writer.hpp"

namespace toptrace::media::testing {
namespace {

// Every media test binary runs with libav's chatter off (x264 prints its settings per file).
class QuietLibav : public ::testing::Environment {
  void SetUp() override { quiet_libav_log(); }
};
[[maybe_unused]] ::testing::Environment* const kQuiet =
    ::testing::AddGlobalTestEnvironment(new QuietLibav);  // gtest takes ownership

void ok(int result, const std::string& what) {
  if (result < 0) throw std::runtime_error(what + ": " + av::error_text(result));
}

std::string tag(AVDictionary* metadata, const char* key) {
  const AVDictionaryEntry* entry = av_dict_get(metadata, key, nullptr, 0);
  return entry ? entry->value : "";
}

std::uint64_t read_be(std::istream& in, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | static_cast<std::uint8_t>(in.get());
  return value;
}

}  // namespace

DecodedMp4 decode_mp4(const std::filesystem::path& path, bool keep_pixels) {
  AVFormatContext* raw = nullptr;
  ok(avformat_open_input(&raw, path.c_str(), nullptr, nullptr), "open " + path.string());
  av::InputFormatPtr format(raw);
  ok(avformat_find_stream_info(format.get(), nullptr), "stream info");
  const int index = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  ok(index, "no video stream");
  AVStream* stream = format->streams[index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!decoder) throw std::runtime_error("no decoder");
  av::CodecContextPtr codec(avcodec_alloc_context3(decoder));
  ok(avcodec_parameters_to_context(codec.get(), stream->codecpar), "decoder parameters");
  codec->thread_count = 1;
  ok(avcodec_open2(codec.get(), decoder, nullptr), "open decoder");

  DecodedMp4 out;
  out.codec = avcodec_get_name(stream->codecpar->codec_id);
  const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  out.pix_fmt = pix ? pix : "";
  out.width = stream->codecpar->width;
  out.height = stream->codecpar->height;
  out.color_space = av_color_space_name(stream->codecpar->color_space);
  out.color_range = av_color_range_name(stream->codecpar->color_range);
  out.color_primaries = av_color_primaries_name(stream->codecpar->color_primaries);
  out.color_trc = av_color_transfer_name(stream->codecpar->color_trc);
  out.stream_nb_frames = stream->nb_frames;
  out.stream_duration = stream->duration;
  out.stream_tb_num = stream->time_base.num;
  out.stream_tb_den = stream->time_base.den;
  out.format_duration_us = format->duration;
  out.title = tag(format->metadata, "title");
  out.comment = tag(format->metadata, "comment");
  out.encoder = tag(format->metadata, "encoder");

  av::SwsPtr to_rgba(sws_getContext(
      out.width, out.height, AV_PIX_FMT_YUV420P, out.width, out.height, AV_PIX_FMT_RGBA,
      SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr));
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  ok(sws_setColorspaceDetails(to_rgba.get(), bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16),
     "sws colourspace");
  av::PacketPtr packet(av_packet_alloc());
  av::FramePtr frame(av_frame_alloc());
  auto receive_all = [&] {
    for (;;) {
      const int got = avcodec_receive_frame(codec.get(), frame.get());
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      ok(got, "decode");
      out.pts.push_back(frame->best_effort_timestamp);
      if (!keep_pixels) {
        av_frame_unref(frame.get());
        continue;
      }
      std::vector<std::uint8_t> y(static_cast<std::size_t>(out.width) * out.height);
      for (int row = 0; row < out.height; ++row)
        std::copy_n(frame->data[0] + row * frame->linesize[0], out.width,
                    y.data() + static_cast<std::size_t>(row) * out.width);
      out.luma.push_back(std::move(y));
      Image image(out.width, out.height);
      std::uint8_t* dst[1] = {image.rgba.data()};
      const int dst_stride[1] = {out.width * 4};
      sws_scale(to_rgba.get(), frame->data, frame->linesize, 0, out.height, dst, dst_stride);
      out.rgba.push_back(std::move(image));
      av_frame_unref(frame.get());
    }
  };
  while (av_read_frame(format.get(), packet.get()) >= 0) {
    if (packet->stream_index == index) ok(avcodec_send_packet(codec.get(), packet.get()), "send");
    av_packet_unref(packet.get());
    receive_all();
  }
  ok(avcodec_send_packet(codec.get(), nullptr), "flush");
  receive_all();
  return out;
}

std::vector<std::string> top_level_atoms(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const auto size = std::filesystem::file_size(path);
  std::vector<std::string> atoms;
  std::uint64_t pos = 0;
  while (pos + 8 <= size) {
    in.seekg(static_cast<std::streamoff>(pos));
    std::uint64_t length = read_be(in, 4);
    std::string type(4, ' ');
    in.read(type.data(), 4);
    if (length == 1) length = read_be(in, 8);  // 64-bit size follows
    if (length == 0) length = size - pos;      // to the end of the file
    if (length < 8) throw std::runtime_error("bad atom size in " + path.string());
    atoms.push_back(type);
    pos += length;
  }
  if (pos != size) throw std::runtime_error("atoms do not tile " + path.string());
  return atoms;
}

MovieHeader movie_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const auto size = std::filesystem::file_size(path);
  // Walk the top level to moov, then moov's children to mvhd.
  std::uint64_t pos = 0, end = size;
  for (const char* wanted : {"moov", "mvhd"}) {
    bool found = false;
    while (pos + 8 <= end) {
      in.seekg(static_cast<std::streamoff>(pos));
      const std::uint64_t length = read_be(in, 4);
      std::string type(4, ' ');
      in.read(type.data(), 4);
      if (type == wanted) {
        end = pos + length;
        pos += 8;
        found = true;
        break;
      }
      pos += length;
    }
    if (!found) throw std::runtime_error(std::string("no ") + wanted + " in " + path.string());
  }
  in.seekg(static_cast<std::streamoff>(pos));
  const auto version = read_be(in, 1);
  read_be(in, 3);  // flags
  const int field = version == 1 ? 8 : 4;
  read_be(in, field);  // creation time
  read_be(in, field);  // modification time
  MovieHeader header;
  header.timescale = read_be(in, 4);
  header.duration = read_be(in, field);
  return header;
}

std::vector<std::uint8_t> bt709_limited_luma(const Image& image) {
  std::vector<std::uint8_t> y(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::uint8_t* p = image.rgba.data() + 4 * i;
    const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];  // BT.709, 0..255
    y[i] = static_cast<std::uint8_t>(std::lround(16.0 + luma * 219.0 / 255.0));
  }
  return y;
}

}  // namespace toptrace::media::testing
