#pragma once
// Where animation frames go: an MP4, a PNG sequence, or both, behind one small interface.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "media/mp4_writer.hpp"
#include "util/image.hpp"

namespace toptrace::media {

// Frames arrive in order, all the same size. After finish() or abort() no more writes.
//
// A frame loop reuses buffers instead of allocating one per frame (a fresh 8 MB frame at 1080p
// costs ~2000 page faults): take_spent_frame() hands back a frame the sink has finished with,
// which the caller renders into and writes again.
//   Image image = sink.take_spent_frame();   // empty at first
//   renderer.render_into(scene, image);
//   sink.write(std::move(image));
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes the frame by value: callers std::move() a frame they are done with (no copy).
  virtual void write(Image frame) = 0;
  // The same for a frame the caller keeps. Sinks that do not hold frames (an MP4 encoder)
  // use it in place; the default copies it into write().
  virtual void write_borrowed(const Image& frame) { write(frame); }
  // A frame buffer the sink no longer needs (old pixels, any size), or an empty Image.
  virtual Image take_spent_frame() { return {}; }
  // Completes the output (the MP4 is renamed into place). Throws when that fails.
  virtual void finish() = 0;
  // Gives up: nothing incomplete stays at a final path. Never throws.
  virtual void abort() noexcept = 0;
  // Frames accepted into the output so far.
  virtual std::int64_t frames_written() const = 0;
  // What the output holds, for messages: "out.mp4 (120 frames, 4.000 s at 30/1 fps)".
  virtual std::string summary() const = 0;
};

// An MP4 file (see Mp4Writer for the guarantees).
class Mp4Sink final : public FrameSink {
 public:
  Mp4Sink(const std::filesystem::path& path, const Mp4Options& options);
  void write(Image frame) override;
  void write_borrowed(const Image& frame) override;
  Image take_spent_frame() override { return std::move(spare_); }
  void finish() override;
  void abort() noexcept override;
  std::int64_t frames_written() const override;
  std::string summary() const override;

 private:
  Mp4Writer writer_;
  FrameRate fps_;
  Image spare_;  // the last frame written, for the caller to reuse
};

struct PngSequenceOptions {
  // Encoder threads; 0: one per hardware thread. The files do not depend on it.
  int threads = 0;
  // Frames accepted and not yet on disk, in bytes of RGBA (but always room for one frame per
  // thread): write() blocks beyond it, so a slow disk or encoder holds the renderer back
  // instead of filling memory.
  std::size_t queue_bytes = std::size_t{32} << 20;
};

// The most memory a PngSequenceSink of width x height frames holds at once on `cores` cores
// (one worker each, with its filtered rows and compressed bytes; the frames queued for them): an
// upper bound of the measured peaks.
std::uint64_t png_sequence_memory_bytes(int width, int height, const PngSequenceOptions& options,
                                        int cores);

// frame_00000.png, frame_00001.png, ... in `folder` (created if missing: confined, with
// the first frame; else now, in a parent that must exist). Frames are encoded on worker threads
// while the caller renders the next ones, and written strictly in order, each atomically (temporary
// + rename): the folder only ever holds whole files, frames 0 .. n-1 with no gap, whatever the
// threads do. An encode or write error stops the sequence at the frame that failed (later frames
// are not written) and is rethrown by the next write() or finish(), naming the frame that failed
// and the complete frames kept (a full disk). finish() waits until every accepted frame is written;
// abort() drops the frames not yet written and keeps those already written. Existing files of
// the same names are replaced. The folder's record (util/file_record.hpp) lists the frames written
// there; when the sequence ends (finished or not), the frames an earlier sequence recorded beyond
// this one's last are removed, so a rerun with fewer frames leaves none of the old ones.
class PngSequenceSink final : public FrameSink {
 public:
  // `confined_to`: the output folder the frames must stay inside (AtomicFile): no symbolic link
  // inside it is followed. Empty: the folder as given.
  explicit PngSequenceSink(std::filesystem::path folder, PngSequenceOptions options = {},
                           std::filesystem::path confined_to = {});
  ~PngSequenceSink() override;  // without finish(): abort()
  PngSequenceSink(const PngSequenceSink&) = delete;
  PngSequenceSink& operator=(const PngSequenceSink&) = delete;

  void write(Image frame) override;
  // Copies the frame into a spent buffer of the sequence's own (no fresh allocation).
  void write_borrowed(const Image& frame) override;
  Image take_spent_frame() override;
  void finish() override;
  void abort() noexcept override;
  // Frames whose files are in place.
  std::int64_t frames_written() const override;
  std::string summary() const override;

  // "frame_00042.png": the name of frame `index`.
  static std::string frame_name(std::int64_t index);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Sends every frame to each of `sinks`, in the order given: the first ones borrow it, the
// last one takes it (so an MP4 followed by a PNG sequence needs no copy for the MP4).
class TeeSink final : public FrameSink {
 public:
  explicit TeeSink(std::vector<std::unique_ptr<FrameSink>> sinks);
  void write(Image frame) override;
  void write_borrowed(const Image& frame) override;
  Image take_spent_frame() override;
  void finish() override;
  void abort() noexcept override;
  std::int64_t frames_written() const override;
  std::string summary() const override;

 private:
  std::vector<std::unique_ptr<FrameSink>> sinks_;
};

}  // namespace toptrace::media
