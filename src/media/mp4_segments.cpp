#include "media/mp4_segments.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <vector>

#include "media/libav_raii.hpp"
#include "media/mp4_writer.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/interrupt.hpp"
#include "util/same_file.hpp"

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
  // Each bound before the next is used: a forged tag claims anything (10^12 segments, frames
  // that overflow a sum).
  if (!hex || t.total_frames < 1 || t.total_frames > kMaxSegmentTotalFrames || t.index < 1 ||
      t.index > t.count || t.count > static_cast<std::size_t>(t.total_frames) || t.frames < 1 ||
      t.first_frame < 0 || t.first_frame > t.total_frames ||
      t.frames > t.total_frames - t.first_frame)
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
  AVRational frame_duration{0, 1};  // s, from the packets
};

Segment open_segment(const std::filesystem::path& path) {
  const std::string name = path.string();
  Segment s;
  s.path = path;
  AVFormatContext* raw = nullptr;
  require_regular_input_file(path, "segment");  // libavformat would wait on a FIFO for ever
  if (const int e = avformat_open_input(&raw, name.c_str(), nullptr, nullptr); e < 0)
    throw InputError(name + ": cannot open the segment: " + av::error_text(e));
  s.format.reset(raw);
  if (const int e = avformat_find_stream_info(raw, nullptr); e < 0)
    throw InputError(name + ": cannot read the segment: " + av::error_text(e));
  const int stream = av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (stream < 0 || raw->nb_streams != 1)
    throw InputError(name + ": not a toptrace segment (expected one video stream)");
  s.video = raw->streams[stream];
  const std::string description = tag_of(raw->metadata, "description");
  const std::optional<SegmentTag> tag = parse_segment_tag(description);
  if (!tag && description.starts_with("toptrace segment "))
    throw InputError(name + ": its segment tag \"" + description.substr(0, 120) +
                     "\" is not one toptrace writes (counts out of range, or malformed): render "
                     "the segment again");
  if (!tag)
    throw InputError(name +
                     ": not a toptrace segment (no segment tag: render it with "
                     "`toptrace render SCENE --mp4 FILE --segment I/N`)");
  s.tag = *tag;
  return s;
}

// Reads every packet of `s` once (no decoding) and checks that the file holds what its tag
// says, whole; sets s.frame_duration. Leaves the demuxer at the start again.
void check_whole(Segment& s) {
  const std::string name = s.path.string();
  const SegmentTag& t = s.tag;
  const auto fail = [&](const std::string& why) {
    throw InputError(
        fmt::format("{}: segment {}/{} is not whole: {} (its tag says {} frames; "
                    "render it again)",
                    name, t.index, t.count, why, t.frames));
  };
  AVStream& v = *s.video;
  const int listed = avformat_index_get_entries_count(&v);
  if (listed != t.frames) fail(fmt::format("its index lists {} frames", listed));
  // The data of every listed packet must lie inside the file: bytes cut off the end are missing
  // data even where the index (moov, at the front) is whole.
  const std::int64_t size = avio_size(s.format->pb);
  for (int i = 0; i < listed; ++i) {
    const AVIndexEntry* e = avformat_index_get_entry(&v, i);
    if (!e || e->size <= 0 || (size >= 0 && e->pos + e->size > size))
      fail(
          fmt::format("frame data of packet {} lies past the end of the file ({} bytes)", i, size));
  }
  av::PacketPtr packet(av_packet_alloc());
  if (!packet) throw RuntimeError(name + ": out of memory for a packet");
  std::int64_t packets = 0, max_pts = -1, duration = 0;
  std::vector<bool> seen(static_cast<std::size_t>(t.frames), false);
  for (;;) {
    const int got = av_read_frame(s.format.get(), packet.get());
    if (got == AVERROR_EOF) break;
    if (got < 0) fail(fmt::format("packet {} cannot be read: {}", packets, av::error_text(got)));
    if (packet->stream_index != v.index) {
      av_packet_unref(packet.get());
      continue;
    }
    const bool corrupt = packet->flags & AV_PKT_FLAG_CORRUPT;
    const bool key = packet->flags & AV_PKT_FLAG_KEY;
    const std::int64_t pts = packet->pts, d = packet->duration;
    av_packet_unref(packet.get());
    if (corrupt) fail(fmt::format("packet {} is cut short", packets));
    if (packets == 0 && !key) fail("its first frame is not a key frame");
    if (d <= 0 || (duration != 0 && d != duration))
      fail(fmt::format("packet {} lasts {} ticks, the others {}", packets, d, duration));
    duration = d;
    // pts in frames: toptrace writes frame k at pts k (the stream counts in 1/fps or a multiple).
    if (pts == AV_NOPTS_VALUE || pts % d != 0 || pts / d < 0 || pts / d >= t.frames ||
        seen[static_cast<std::size_t>(pts / d)])
      fail(fmt::format("packet {} shows a frame outside 0 ... {} or twice", packets, t.frames - 1));
    seen[static_cast<std::size_t>(pts / d)] = true;
    max_pts = std::max(max_pts, pts / d);
    if (++packets > t.frames) fail(fmt::format("it holds more than {} packets", t.frames));
  }
  if (packets != t.frames) fail(fmt::format("it holds {} frames", packets));
  if (max_pts != t.frames - 1) fail(fmt::format("its last frame is {}", max_pts));
  s.frame_duration = av_mul_q(AVRational{static_cast<int>(duration), 1}, v.time_base);
  if (s.frame_duration.num <= 0 || s.frame_duration.den <= 0) fail("it has no frame rate");
  if (av_seek_frame(s.format.get(), v.index, 0, AVSEEK_FLAG_BACKWARD) < 0)
    throw InputError(name + ": cannot read the segment again from its start");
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
    // The frame rate from the packets' durations: the average libavformat derives from a
    // segment's frame count and length is off for one whose last GOP is a lone frame.
    const AVCodecParameters& q = *s.video->codecpar;
    const bool same = q.codec_id == p.codec_id && q.width == p.width && q.height == p.height &&
                      q.extradata_size == p.extradata_size &&
                      std::equal(q.extradata, q.extradata + q.extradata_size, p.extradata) &&
                      av_cmp_q(s.frame_duration, first.frame_duration) == 0;
    require_input(same, fmt::format("{}: its video parameters (codec, size, frame rate, H.264 "
                                    "headers) differ from {}'s",
                                    name, first.path.string()));
  }
  // Name the first few missing segments; a forged count must not make a list of them all.
  constexpr std::size_t kNamed = 10;
  std::vector<std::string> missing;
  std::size_t missing_count = first.tag.count - by_index.size();
  for (std::size_t i = 1; i <= first.tag.count && missing.size() < kNamed; ++i)
    if (!by_index.count(i)) missing.push_back(fmt::format("{}/{}", i, first.tag.count));
  if (missing_count > missing.size())
    missing.push_back(fmt::format("and {} more", missing_count - missing.size()));
  require_input(missing_count == 0, fmt::format("{}: missing segment{} {} of render {}",
                                                first.path.string(), missing_count > 1 ? "s" : "",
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

// Before any work: the output is a file in a folder that exists, and none of the inputs.
void check_output(const std::filesystem::path& output,
                  const std::vector<std::filesystem::path>& paths) {
  const std::string name = output.string();
  std::error_code ec;
  require_input(!std::filesystem::is_directory(output, ec),
                "merge: " + name + " is a folder, expected the joined MP4's file name");
  const auto parent = output.parent_path();
  require_input(parent.empty() || std::filesystem::is_directory(parent, ec),
                name + ": cannot write MP4: folder " + parent.string() + " does not exist");
  refuse_output_among_inputs(output, paths, "merge");
}

}  // namespace

SegmentFile verify_segment(const std::filesystem::path& path,
                           const std::optional<SegmentTag>& expected) {
  Segment s = open_segment(path);
  if (expected && format_segment_tag(*expected) != format_segment_tag(s.tag))
    throw InputError(path.string() + ": its tag reads \"" + format_segment_tag(s.tag) +
                     "\", expected \"" + format_segment_tag(*expected) + "\"");
  check_whole(s);
  const AVRational fps = av_inv_q(s.frame_duration);
  return {s.tag, fps.num, fps.den};
}

MergeResult merge_segments(const std::filesystem::path& output,
                           const std::vector<std::filesystem::path>& paths) {
  require_input(!paths.empty(), "merge: no segments given");
  check_output(output, paths);
  std::vector<Segment> segments;
  for (const auto& path : paths) {
    segments.push_back(open_segment(path));
    check_whole(segments.back());
  }
  check_complete(segments);

  const Segment& first = segments.front();
  const AVRational frame_tb = first.frame_duration;  // one tick per frame, as Mp4Writer writes
  const AVRational fps = av_inv_q(frame_tb);
  const std::string name = output.string();
  const std::string kept = "nothing was written to " + name;
  throw_if_interrupted(kept);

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
  const auto check_io = [&](const std::string& what) {
    if (out->pb->error < 0) av::check(out->pb->error, name + ": " + what);
  };
  check_io("writing the MP4 header");

  av::PacketPtr packet(av_packet_alloc());
  if (!packet) throw RuntimeError(name + ": out of memory for a packet");
  MergeResult result;
  for (const Segment& s : segments) {
    std::int64_t packets = 0;
    for (;;) {
      throw_if_interrupted(kept);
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
      check_io("writing video data to " + temp);
      ++packets;
    }
    require_input(packets == s.tag.frames,
                  fmt::format("{}: holds {} frames, its tag says {} (truncated?)", s.path.string(),
                              packets, s.tag.frames));
    result.frames += packets;
    ++result.segments;
  }
  throw_if_interrupted(kept);
  av::check(av_write_trailer(out.get()), name + ": writing the MP4 trailer (moov)");
  check_io("writing the MP4");
  av::check(avio_closep(&out->pb), name + ": closing the MP4 file");
  out.reset();
  file.commit();
  result.seconds = static_cast<double>(result.frames) * fps.den / fps.num;
  return result;
}

}  // namespace toptrace::media
