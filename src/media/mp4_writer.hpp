#pragma once
// H.264 (libx264) in MP4, written in-process with libavformat/libavcodec; frames converted to
// yuv420p by rgba_to_yuv420.
//
// Guarantees: yuv420p, BT.709 limited range (signalled in the stream and the container),
// moov before mdat (+faststart), time base 1/fps with pts = frame index, so N frames at F fps
// last exactly N/F s; the encoder is drained on finish(). Every GOP (gop_frames frames, the last
// one shorter) is encoded by a fresh x264 encoder and starts on an IDR frame, so a GOP's bytes
// depend on its own frames only: a video rendered in GOP-aligned segments and joined by
// merge_segments() (mp4_segments.hpp) holds the same packets as one rendered whole. The file is
// written under a temporary name beside the final path and renamed only after the trailer is
// written: the final path holds a complete, playable MP4 or nothing.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "util/image.hpp"

namespace toptrace::media {

// A frame rate as a fraction, e.g. {30000, 1001} for NTSC 29.97.
struct FrameRate {
  int num = 30;  // frames ...
  int den = 1;   // ... per this many seconds
};

struct Mp4Options {
  int width = 0;    // pixels, must be even (yuv420p has 2x2 chroma blocks)
  int height = 0;   // pixels, must be even
  FrameRate fps{};  // frames per second
  int crf = 18;     // x264 constant rate factor, 0 (lossless) .. 51; 18 ≈ visually lossless
  std::string preset = "veryfast";  // x264 preset: ultrafast .. placebo
  // x264 worker threads. Fixed (not 0 = "auto") so the same frames give the same bytes on
  // any machine; x264 is deterministic for a given thread count.
  int threads = 2;
  std::string title;  // MP4 ©nam, e.g. the scene's title; empty = none
  // Frames per GOP (key frame interval); 0: default_gop_frames(fps), about 2 s.
  int gop_frames = 0;
  std::string description;  // MP4 desc, e.g. a segment's tag (mp4_segments.hpp); empty = none
  // The output folder the file is confined to (AtomicFile): no symbolic link inside it is
  // followed. Empty: the path as given.
  std::filesystem::path confined_to;
  // Called by finish() with the complete temporary file before it gets its final name (a
  // segment is read back and checked against its tag); an exception from it discards the file.
  std::function<void(const std::filesystem::path&)> verify;
};

// The movie timescale (mvhd, edit lists) of toptrace's MP4s: fps.num * 2^k >= 10000, the one the
// mp4 muxer picks for the track, so N frames at F fps last exactly N/F s there too.
std::int64_t movie_timescale(FrameRate fps);

// About 2 s of frames (at least 1): a key frame that often keeps seeking in browsers quick.
int default_gop_frames(FrameRate fps);

// Where an MP4's time went so far, ms: RGBA → yuv420p (rgba_to_yuv420), and handing frames to
// libx264 and muxing what comes back (with x264's own threads, encoding that overlaps the
// caller is not counted; with sliced threads, above 720p, it all is).
struct Mp4Timings {
  double convert_ms = 0;
  double encode_ms = 0;
};

// Encodes RGBA frames of exactly options.width x options.height into `path`.
// Odd sizes are refused (InputError) rather than padded, so the video never shows a row or
// column the renderer did not draw.
class Mp4Writer {
 public:
  // Opens the encoder and the temporary file. Throws InputError for bad options (odd or
  // non-positive size, bad fps/crf/preset, missing output folder), RuntimeError when libav fails.
  Mp4Writer(const std::filesystem::path& path, const Mp4Options& options);
  ~Mp4Writer();  // without finish(): same as abort()
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;
  Mp4Writer(Mp4Writer&&) noexcept;
  Mp4Writer& operator=(Mp4Writer&&) noexcept;

  // Appends one frame (pts = number of frames written so far). Throws InputError on a size
  // mismatch, RuntimeError when encoding or writing fails (the writer is then aborted).
  void write(const Image& frame);
  // Drains the encoder, writes the trailer (moving moov to the front), runs options.verify on
  // the temporary file, renames into place.
  void finish();
  // Removes the temporary file; nothing appears at the final path. Idempotent, never throws.
  void abort() noexcept;

  std::int64_t frames_written() const;
  const std::filesystem::path& path() const;
  const Mp4Timings& timings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// libav logs to stderr at level "info" (x264 prints its settings and statistics per file),
// which would break up the progress bar. Call once from main to keep warnings and errors
// only; it sets libav's own process-wide log level.
void quiet_libav_log();
// Only fatal messages: for commands that read users' videos and report a corrupt one themselves,
// by name (`hash --record/--check`), where libav's own lines would only repeat it.
void silence_libav_log();

}  // namespace toptrace::media
