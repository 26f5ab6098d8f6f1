#include "media/mp4_segments.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "media/libav_raii.hpp"
#include "media/mp4_writer.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::media {

FrameRange segment_frames(std::int64_t total, int gop, std::size_t index, std::size_t count) {
  require_input(total > 0 && gop > 0, "--segment: the animation has no frames");
  require_input(index >= 1 && index <= count,
                fmt::format("--segment: found {}/{}, expected 1 <= I <= N", index, count));
  const std::int64_t gops = (total + gop - 1) / gop;
  const auto n = static_cast<std::int64_t>(count);
  require_input(n <= gops, fmt::format("--segment: found {} segments, but the animation's {} "
                                       "frames make only {} GOPs of {} frames (a segment starts "
                                       "on a key frame); use at most {} segments",
                                       count, total, gops, gop, gops));
  const auto i = static_cast<std::int64_t>(index) - 1;
  const std::int64_t first_gop = i * gops / n, end_gop = (i + 1) * gops / n;
  return {first_gop * gop, std::min(total, end_gop * gop)};
}

std::string format_segment_tag(const SegmentTag& t) {
  return fmt::format("toptrace segment {}/{} frames {}+{} of {} render {}", t.index, t.count,
                     t.first_frame, t.frames, t.total_frames, t.render);
}

std::optional<SegmentTag> parse_segment_tag(std::string_view text) {
  if (text.size() > 200) return std::nullopt;
  const std::string line(text);
  unsigned long long index = 0, count = 0;
  long long first = 0, frames = 0, total = 0;
  char render[65] = {};
  if (std::sscanf(line.c_str(), "toptrace segment %llu/%llu frames %lld+%lld of %lld render %64s",
                  &index, &count, &first, &frames, &total, render) != 6)
    return std::nullopt;
  SegmentTag t{index, count, first, frames, total, render};
  const bool hex =
      !t.render.empty() && t.render.find_first_not_of("0123456789abcdef") == std::string::npos;
  if (!hex || t.index < 1 || t.index > t.count || t.frames < 1 || t.first_frame < 0 ||
      t.first_frame + t.frames > t.total_frames)
    return std::nullopt;
  if (format_segment_tag(t) != line) return std::nullopt;  // exactly the form we write
  return t;
}

namespace {

std::string tag_of(AVDictionary* metadata, const char* key) {
  const AVDictionaryEntry* e = av_dict_get(metadata, key, nullptr, 0);
  return e ? e->value : "";
}

// One segment file, open for reading, with its tag and video stream.
struct Segment {
  std::filesystem::path path;
  av::InputFormatPtr format;
  AVStream* video = nullptr;  // owned by `format`
  SegmentTag tag;
};

Segment open_segment(const std::filesystem::path& path) {
  const std::string name = path.string();
  Segment s;
  s.path = path;
  AVFormatContext* raw = nullptr;
  if (const int e = avformat_open_input(&raw, name.c_str(), nullptr, nullptr); e < 0)
    throw InputError(name + ": cannot open the segment: " + av::error_text(e));
  s.format.reset(raw);
  if (const int e = avformat_find_stream_info(raw, nullptr); e < 0)
    throw InputError(name + ": cannot read the segment: " + av::error_text(e));
  const int stream = av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (stream < 0 || raw->nb_streams != 1)
    throw InputError(name + ": not a toptrace segment (expected one video stream)");
  s.video = raw->streams[stream];
  const std::optional<SegmentTag> tag = parse_segment_tag(tag_of(raw->metadata, "description"));
  if (!tag)
    throw InputError(name +
                     ": not a toptrace segment (no segment tag: render it with "
                     "`toptrace render SCENE --mp4 FILE --segment I/N`)");
  s.tag = *tag;
  return s;
}

// The segments sorted by index, checked to be the complete set of one render, with one set of
// video parameters.
void check_complete(std::vector<Segment>& segments) {
  std::sort(segments.begin(), segments.end(),
            [](const Segment& a, const Segment& b) { return a.tag.index < b.tag.index; });
  const Segment& first = segments.front();
  const AVCodecParameters& p = *first.video->codecpar;
  std::map<std::size_t, const Segment*> by_index;
  for (const Segment& s : segments) {
    const std::string name = s.path.string();
    require_input(s.tag.render == first.tag.render && s.tag.count == first.tag.count &&
                      s.tag.total_frames == first.tag.total_frames,
                  fmt::format("{}: segment {}/{} of render {} ({} frames), but {} is a segment of "
                              "render {} ({} frames): segments of different renders cannot be "
                              "joined",
                              name, s.tag.index, s.tag.count, s.tag.render, s.tag.total_frames,
                              first.path.string(), first.tag.render, first.tag.total_frames));
    const auto [it, fresh] = by_index.emplace(s.tag.index, &s);
    require_input(fresh, fmt::format("{}: segment {}/{} is given twice (also {})", name,
                                     s.tag.index, s.tag.count, it->second->path.string()));
    const AVCodecParameters& q = *s.video->codecpar;
    const bool same = q.codec_id == p.codec_id && q.width == p.width && q.height == p.height &&
                      q.extradata_size == p.extradata_size &&
                      std::equal(q.extradata, q.extradata + q.extradata_size, p.extradata) &&
                      av_cmp_q(s.video->avg_frame_rate, first.video->avg_frame_rate) == 0;
    require_input(same, fmt::format("{}: its video parameters (codec, size, frame rate, H.264 "
                                    "headers) differ from {}'s",
                                    name, first.path.string()));
  }
  std::vector<std::string> missing;
  for (std::size_t i = 1; i <= first.tag.count; ++i)
    if (!by_index.count(i)) missing.push_back(fmt::format("{}/{}", i, first.tag.count));
  require_input(missing.empty(), fmt::format("{}: missing segment{} {} of render {}",
                                             first.path.string(), missing.size() > 1 ? "s" : "",
                                             fmt::join(missing, ", "), first.tag.render));
  std::int64_t next = 0;
  for (const Segment& s : segments) {
    require_input(s.tag.first_frame == next,
                  fmt::format("{}: segment {}/{} starts at frame {}, expected {}", s.path.string(),
                              s.tag.index, s.tag.count, s.tag.first_frame, next));
    next += s.tag.frames;
  }
  require_input(next == first.tag.total_frames,
                fmt::format("{}: the segments hold {} frames, expected {}", first.path.string(),
                            next, first.tag.total_frames));
}

}  // namespace

MergeResult merge_segments(const std::filesystem::path& output,
                           const std::vector<std::filesystem::path>& paths) {
  require_input(!paths.empty(), "merge: no segments given");
  std::vector<Segment> segments;
  for (const auto& path : paths) segments.push_back(open_segment(path));
  check_complete(segments);

  const Segment& first = segments.front();
  const AVRational fps = first.video->avg_frame_rate;
  require_input(fps.num > 0 && fps.den > 0,
                first.path.string() + ": the segment has no frame rate");
  const AVRational frame_tb = av_inv_q(fps);  // one tick per frame, as Mp4Writer writes
  const std::string name = output.string();
  const auto parent = output.parent_path();
  require_input(parent.empty() || std::filesystem::is_directory(parent),
                name + ": cannot write MP4: folder " + parent.string() + " does not exist");

  AtomicFile file(output);
  const std::string temp = file.temp_path().string();
  av::OutputFormatPtr out;
  {
    AVFormatContext* raw = nullptr;
    av::check(avformat_alloc_output_context2(&raw, nullptr, "mp4", temp.c_str()),
              name + ": creating the MP4 muxer");
    out.reset(raw);
  }
  AVStream* stream = avformat_new_stream(out.get(), nullptr);
  if (!stream) throw RuntimeError(name + ": cannot add a video stream");
  av::check(avcodec_parameters_copy(stream->codecpar, first.video->codecpar),
            name + ": copying the video parameters");
  stream->codecpar->codec_tag = 0;
  stream->time_base = frame_tb;
  stream->avg_frame_rate = fps;
  for (const char* key : {"title", "comment"})
    if (const std::string v = tag_of(first.format->metadata, key); !v.empty())
      av_dict_set(&out->metadata, key, v.c_str(), 0);
  av::check(avio_open(&out->pb, temp.c_str(), AVIO_FLAG_WRITE),
            name + ": cannot open temporary file " + temp + " for writing");
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  av_dict_set_int(&options, "movie_timescale", movie_timescale({fps.num, fps.den}), 0);
  const int header = avformat_write_header(out.get(), &options);
  av_dict_free(&options);
  av::check(header, name + ": writing the MP4 header");

  av::PacketPtr packet(av_packet_alloc());
  if (!packet) throw RuntimeError(name + ": out of memory for a packet");
  MergeResult result;
  for (const Segment& s : segments) {
    std::int64_t packets = 0;
    for (;;) {
      const int got = av_read_frame(s.format.get(), packet.get());
      if (got == AVERROR_EOF) break;
      if (got < 0)
        throw InputError(s.path.string() + ": cannot read the segment: " + av::error_text(got));
      if (packet->stream_index != s.video->index) {
        av_packet_unref(packet.get());
        continue;
      }
      av_packet_rescale_ts(packet.get(), s.video->time_base, frame_tb);
      packet->pts += s.tag.first_frame;
      packet->dts += s.tag.first_frame;
      packet->duration = 1;
      packet->pos = -1;
      packet->stream_index = stream->index;
      av_packet_rescale_ts(packet.get(), frame_tb, stream->time_base);
      av::check(av_interleaved_write_frame(out.get(), packet.get()),
                name + ": writing video data to " + temp);
      if (out->pb->error < 0) av::check(out->pb->error, name + ": writing video data to " + temp);
      ++packets;
    }
    require_input(packets == s.tag.frames,
                  fmt::format("{}: holds {} frames, its tag says {} (truncated?)", s.path.string(),
                              packets, s.tag.frames));
    result.frames += packets;
    ++result.segments;
  }
  av::check(av_write_trailer(out.get()), name + ": writing the MP4 trailer (moov)");
  if (out->pb->error < 0) av::check(out->pb->error, name + ": writing the MP4");
  av::check(avio_closep(&out->pb), name + ": closing the MP4 file");
  out.reset();
  file.commit();
  result.seconds = static_cast<double>(result.frames) * fps.den / fps.num;
  return result;
}

}  // namespace toptrace::media
