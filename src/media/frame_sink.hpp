#pragma once
// Where animation frames go: an MP4, a PNG sequence, or both, behind one small interface.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "media/mp4_writer.hpp"
#include "util/image.hpp"

namespace toptrace::media {

// Frames arrive in order, all the same size. After finish() or abort() no more writes.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Takes the frame by value: callers std::move() a frame they are done with (no copy).
  virtual void write(Image frame) = 0;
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
  void finish() override;
  void abort() noexcept override;
  std::int64_t frames_written() const override;
  std::string summary() const override;

 private:
  Mp4Writer writer_;
  FrameRate fps_;
};

// frame_00000.png, frame_00001.png, ... in `folder` (created if missing; its parent must
// exist). Each PNG is written atomically, so every file present is complete; abort() keeps
// the frames already written, and so does a write error (a full disk): its RuntimeError names
// the frame that failed and the complete frames kept. Existing files of the same names are
// replaced.
class PngSequenceSink final : public FrameSink {
 public:
  explicit PngSequenceSink(std::filesystem::path folder);
  void write(Image frame) override;
  void finish() override {}
  void abort() noexcept override {}
  std::int64_t frames_written() const override { return frames_; }
  std::string summary() const override;

  // "frame_00042.png": the name of frame `index`.
  static std::string frame_name(std::int64_t index);

 private:
  std::filesystem::path folder_;
  std::int64_t frames_ = 0;
};

// Sends every frame to each of `sinks`, in the order given.
class TeeSink final : public FrameSink {
 public:
  explicit TeeSink(std::vector<std::unique_ptr<FrameSink>> sinks);
  void write(Image frame) override;
  void finish() override;
  void abort() noexcept override;
  std::int64_t frames_written() const override;
  std::string summary() const override;

 private:
  std::vector<std::unique_ptr<FrameSink>> sinks_;
};

}  // namespace toptrace::media
