#include "media/mp4_writer.hpp"

extern "C" {
#include <libavutil/opt.h>
}

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <string_view>

#include "media/libav_raii.hpp"
#include "media/rgba_to_yuv420.hpp"
#include "media/x264_tuning.hpp"
#include "toptrace/version.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

constexpr std::array<std::string_view, 10> kPresetNames = {
    "ultrafast", "superfast", "veryfast", "faster",   "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};

void validate(const std::filesystem::path& path, const Mp4Options& o) {
  const std::string where = path.string() + ": ";
  require_input(o.width > 0 && o.height > 0, where + "MP4 frame size must be positive, got " +
                                                 std::to_string(o.width) + "x" +
                                                 std::to_string(o.height));
  require_input(o.width % 2 == 0 && o.height % 2 == 0,
                where + "MP4 (H.264 yuv420p) needs an even width and height, got " +
                    std::to_string(o.width) + "x" + std::to_string(o.height) +
                    "; choose an even size such as " + std::to_string(o.width + o.width % 2) + "x" +
                    std::to_string(o.height + o.height % 2));
  require_input(o.fps.num > 0 && o.fps.den > 0, where + "frame rate must be positive, got " +
                                                    std::to_string(o.fps.num) + "/" +
                                                    std::to_string(o.fps.den));
  require_input(o.crf >= 0 && o.crf <= 51,
                where + "crf must be in 0..51, got " + std::to_string(o.crf));
  require_input(std::find(kPresetNames.begin(), kPresetNames.end(), o.preset) != kPresetNames.end(),
                where + "unknown x264 preset '" + o.preset +
                    "', expected one of ultrafast, superfast, veryfast, faster, fast, medium, "
                    "slow, slower, veryslow, placebo");
  require_input(o.gop_frames >= 0,
                where + "gop_frames must be >= 0, got " + std::to_string(o.gop_frames));
  require_input(o.threads >= 0, where + "threads must be >= 0, got " + std::to_string(o.threads));
  const auto parent = path.parent_path();
  require_input(!o.confined_to.empty() || parent.empty() || std::filesystem::is_directory(parent),
                where + "cannot write MP4: folder " + parent.string() + " does not exist");
}

using Clock = std::chrono::steady_clock;
double milliseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

}  // namespace

std::int64_t movie_timescale(FrameRate fps) {
  std::int64_t scale = fps.num;
  while (scale < 10000) scale *= 2;
  return scale;
}

int default_gop_frames(FrameRate fps) {
  return std::max(1, static_cast<int>(std::lround(2.0 * fps.num / fps.den)));
}

struct Mp4Writer::Impl {
  // Declared first so it is destroyed last, after the muxer has closed the file.
  std::optional<AtomicFile> file;
  Mp4Options options;
  av::CodecContextPtr codec;
  av::OutputFormatPtr format;
  AVStream* stream = nullptr;  // owned by `format`
  av::FramePtr frame;
  av::PacketPtr packet;
  std::int64_t frames = 0;
  int gop = 1;                 // frames per GOP, each GOP from a fresh encoder
  std::int64_t gop_start = 0;  // the current encoder's first frame: its pts 0
  Mp4Timings timings;
  bool open = false;       // accepting frames
  bool committed = false;  // renamed into place by finish()

  Impl(const std::filesystem::path& path, const Mp4Options& o);
  std::string name() const { return file->final_path().string(); }
  void open_encoder();
  void next_encoder();
  void open_muxer();
  void open_frame();
  void drain(bool until_eof);
};

Mp4Writer::Impl::Impl(const std::filesystem::path& path, const Mp4Options& o) : options(o) {
  validate(path, o);
  gop = o.gop_frames > 0 ? o.gop_frames : default_gop_frames(o.fps);
  if (o.confined_to.empty())
    file.emplace(path);
  else
    file.emplace(path, o.confined_to);
  open_encoder();
  open_muxer();
  open_frame();
  open = true;
}

void Mp4Writer::Impl::open_encoder() {
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) throw RuntimeError(name() + ": libavcodec was built without the libx264 encoder");
  codec.reset(avcodec_alloc_context3(h264));
  if (!codec) throw RuntimeError(name() + ": cannot allocate the H.264 encoder");
  AVCodecContext& c = *codec;
  c.width = options.width;
  c.height = options.height;
  c.pix_fmt = AV_PIX_FMT_YUV420P;
  c.time_base = AVRational{options.fps.den, options.fps.num};  // one tick per frame
  c.framerate = AVRational{options.fps.num, options.fps.den};
  c.gop_size = gop;  // one GOP per encoder (next_encoder), so x264 never inserts another IDR
  c.thread_count = options.threads;
  c.color_range = AVCOL_RANGE_MPEG;  // limited (16..235): what browsers assume
  c.color_primaries = AVCOL_PRI_BT709;
  c.color_trc = AVCOL_TRC_BT709;
  c.colorspace = AVCOL_SPC_BT709;
  c.chroma_sample_location = AVCHROMA_LOC_CENTER;  // rgba_to_yuv420 averages 2 × 2 pixels
  c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;          // MP4 keeps SPS/PPS in avcC, not in-band
  av::check(av_opt_set(c.priv_data, "preset", options.preset.c_str(), 0),
            name() + ": setting x264 preset '" + options.preset + "'");
  av::check(av_opt_set_double(c.priv_data, "crf", options.crf, 0), name() + ": setting x264 crf");
  // Memory bounded per frame size (x264_tuning.hpp); x264-params is applied after the preset.
  std::string params = x264_params(x264_tuning_for(options.width, options.height), options.preset);
  // x264's threaded lookahead decides frame types from whatever frames have arrived when its
  // thread runs, so under load the same frames gave other bytes (caught by the segment tests);
  // in the encoding thread the output is a function of the frames alone, as segments need.
  params += std::string(params.empty() ? "" : ":") + "sync-lookahead=0";
  if (!params.empty())
    av::check(av_opt_set(c.priv_data, "x264-params", params.c_str(), 0),
              name() + ": setting x264 parameters '" + params + "'");
  av::check(avcodec_open2(&c, h264, nullptr), name() + ": opening the libx264 encoder");
}

void Mp4Writer::Impl::open_muxer() {
  const std::string temp = file->temp_path().string();
  AVFormatContext* raw = nullptr;
  // The format is named: the temporary name has no .mp4 extension to guess from. The muxer's
  // url is the temporary path, which +faststart re-opens for its second pass at trailer time.
  av::check(avformat_alloc_output_context2(&raw, nullptr, "mp4", temp.c_str()),
            name() + ": creating the MP4 muxer");
  format.reset(raw);
  stream = avformat_new_stream(format.get(), nullptr);
  if (!stream) throw RuntimeError(name() + ": cannot add a video stream");
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = codec->framerate;
  av::check(avcodec_parameters_from_context(stream->codecpar, codec.get()),
            name() + ": copying encoder parameters to the MP4 stream");
  if (!options.title.empty()) av_dict_set(&format->metadata, "title", options.title.c_str(), 0);
  // ©cmt names us; ©too stays the muxer's own "Lavf<version>" (movenc writes it itself).
  const std::string made_by = std::string("toptrace ") + kVersion;
  av_dict_set(&format->metadata, "comment", made_by.c_str(), 0);
  if (!options.description.empty())
    av_dict_set(&format->metadata, "description", options.description.c_str(), 0);
  av::check(avio_open(&format->pb, temp.c_str(), AVIO_FLAG_WRITE),
            name() + ": cannot open temporary file " + temp + " for writing");
  AVDictionary* muxer_options = nullptr;
  av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  // mvhd and the edit list count in the movie timescale (default 1000): a multiple of the
  // fps numerator makes N/F seconds exact there too (29.97 fps: 1000 would round).
  av_dict_set_int(&muxer_options, "movie_timescale", movie_timescale(options.fps), 0);
  const int header = avformat_write_header(format.get(), &muxer_options);
  av_dict_free(&muxer_options);
  av::check(header, name() + ": writing the MP4 header");
}

// The YUV frame each RGBA frame is converted into (rgba_to_yuv420.hpp: BT.709, limited range,
// chroma centre sited, as tagged here and on the stream).
void Mp4Writer::Impl::open_frame() {
  const int w = options.width, h = options.height;
  frame.reset(av_frame_alloc());
  packet.reset(av_packet_alloc());
  if (!frame || !packet) throw RuntimeError(name() + ": out of memory for frame buffers");
  frame->format = AV_PIX_FMT_YUV420P;
  frame->width = w;
  frame->height = h;
  frame->color_range = AVCOL_RANGE_MPEG;
  frame->color_primaries = AVCOL_PRI_BT709;
  frame->color_trc = AVCOL_TRC_BT709;
  frame->colorspace = AVCOL_SPC_BT709;
  frame->chroma_location = AVCHROMA_LOC_CENTER;
  av::check(av_frame_get_buffer(frame.get(), 0), name() + ": allocating a YUV frame");
}

// Flushes the encoder of the GOP that ended into the file and opens a fresh one for the next,
// which starts on an IDR frame with empty rate-control and lookahead state: what a segment
// starting at this frame would do. Its headers (SPS/PPS) must equal the stream's.
void Mp4Writer::Impl::next_encoder() {
  av::check(avcodec_send_frame(codec.get(), nullptr), name() + ": flushing the encoder");
  drain(true);
  gop_start = frames;
  open_encoder();
  const AVCodecParameters& p = *stream->codecpar;
  const bool same = p.extradata_size == codec->extradata_size &&
                    std::equal(p.extradata, p.extradata + p.extradata_size, codec->extradata);
  if (!same) throw RuntimeError(name() + ": the encoder's H.264 headers changed between GOPs");
}

// Moves every packet the encoder has ready into the file.
void Mp4Writer::Impl::drain(bool until_eof) {
  for (;;) {
    const int got = avcodec_receive_packet(codec.get(), packet.get());
    if (got == AVERROR(EAGAIN) && !until_eof) return;
    if (got == AVERROR_EOF) return;
    av::check(got, name() + ": encoding H.264");
    packet->duration = 1;  // every frame shows for exactly 1/fps
    packet->pts += gop_start;
    packet->dts += gop_start;
    av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    av::check(av_interleaved_write_frame(format.get(), packet.get()),
              name() + ": writing video data to " + file->temp_path().string());
    // A failed write (a full disk) only sets the I/O context's sticky error; stop at the frame
    // it happened on rather than render the rest of the video for a trailer that must fail.
    if (format->pb->error < 0)
      av::check(format->pb->error,
                name() + ": writing video data to " + file->temp_path().string());
  }
}

Mp4Writer::Mp4Writer(const std::filesystem::path& path, const Mp4Options& options)
    : impl_(std::make_unique<Impl>(path, options)) {}

Mp4Writer::~Mp4Writer() {
  abort();
}
Mp4Writer::Mp4Writer(Mp4Writer&&) noexcept = default;
Mp4Writer& Mp4Writer::operator=(Mp4Writer&& other) noexcept {
  if (this != &other) {
    abort();
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void Mp4Writer::write(const Image& image) {
  Impl& m = *impl_;
  if (!m.open) throw RuntimeError(m.name() + ": MP4 writer is already finished or aborted");
  if (image.width != m.options.width || image.height != m.options.height) {
    throw InputError(m.name() + ": frame " + std::to_string(m.frames) + " is " +
                     std::to_string(image.width) + "x" + std::to_string(image.height) +
                     ", expected " + std::to_string(m.options.width) + "x" +
                     std::to_string(m.options.height));
  }
  try {
    av::check(av_frame_make_writable(m.frame.get()), m.name() + ": reusing the YUV frame");
    const auto t0 = Clock::now();
    AVFrame& f = *m.frame;
    rgba_to_yuv420_bt709(
        image.rgba.data(), image.width, image.height, image.width * 4,
        {f.data[0], f.data[1], f.data[2], f.linesize[0], f.linesize[1], f.linesize[2]});
    const auto t1 = Clock::now();
    if (m.frames > 0 && m.frames % m.gop == 0) m.next_encoder();
    m.frame->pts = m.frames - m.gop_start;
    av::check(avcodec_send_frame(m.codec.get(), m.frame.get()),
              m.name() + ": sending frame " + std::to_string(m.frames) + " to the encoder");
    m.drain(false);
    m.timings.convert_ms += milliseconds(t0, t1);
    m.timings.encode_ms += milliseconds(t1, Clock::now());
    ++m.frames;
  } catch (...) {
    abort();
    throw;
  }
}

void Mp4Writer::finish() {
  Impl& m = *impl_;
  if (!m.open) throw RuntimeError(m.name() + ": MP4 writer is already finished or aborted");
  try {
    const auto t0 = Clock::now();
    av::check(avcodec_send_frame(m.codec.get(), nullptr), m.name() + ": flushing the encoder");
    m.drain(true);
    m.timings.encode_ms += milliseconds(t0, Clock::now());
    // With +faststart the muxer re-reads the temporary file here and rewrites it moov-first.
    av::check(av_write_trailer(m.format.get()), m.name() + ": writing the MP4 trailer (moov)");
    if (m.format->pb->error < 0) av::check(m.format->pb->error, m.name() + ": writing the MP4");
    av::check(avio_closep(&m.format->pb), m.name() + ": closing the MP4 file");
    m.format.reset();
    if (m.options.verify) m.options.verify(m.file->temp_path());
    m.file->commit();
    m.committed = true;
    m.open = false;
  } catch (...) {
    abort();
    throw;
  }
}

void Mp4Writer::abort() noexcept {
  if (!impl_ || impl_->committed) return;
  impl_->open = false;
  impl_->format.reset();  // closes the file before it is removed
  if (impl_->file) impl_->file->discard();
}

void quiet_libav_log() {
  av_log_set_level(AV_LOG_WARNING);
}

void silence_libav_log() {
  av_log_set_level(AV_LOG_FATAL);
}

std::int64_t Mp4Writer::frames_written() const {
  return impl_->frames;
}
const std::filesystem::path& Mp4Writer::path() const {
  return impl_->file->final_path();
}
const Mp4Timings& Mp4Writer::timings() const {
  return impl_->timings;
}

}  // namespace toptrace::media
