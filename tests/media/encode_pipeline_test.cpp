// AsyncSink, PngSequenceSink, TeeSink and the interrupt path, end to end with real files.
#include "media/encode_pipeline.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include "media/png.hpp"
#include "mp4_probe.hpp"
#include "small_mp4.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::media {
namespace {

using testing::moving_disc_frame;
using toptrace::testing::TempDir;

constexpr int kPipelineW = testing::kSmallWidth, kPipelineH = testing::kSmallHeight;

Mp4Options options() {
  return testing::small_mp4_options(25, "pipeline");
}

// Delays each frame by a random 0-3 ms before passing it on: a slow, jittery consumer.
class JitterSink final : public FrameSink {
 public:
  JitterSink(std::unique_ptr<FrameSink> inner, unsigned seed)
      : inner_(std::move(inner)), random_(seed) {}
  void write(Image frame) override {
    std::this_thread::sleep_for(std::chrono::microseconds(random_() % 3000));
    inner_->write(std::move(frame));
  }
  void finish() override { inner_->finish(); }
  void abort() noexcept override { inner_->abort(); }
  std::int64_t frames_written() const override { return inner_->frames_written(); }
  std::string summary() const override { return inner_->summary(); }

 private:
  std::unique_ptr<FrameSink> inner_;
  std::mt19937 random_;
};

// Throws on frame `fail_at`; records whether it was aborted.
class FailingSink final : public FrameSink {
 public:
  FailingSink(int fail_at, bool* aborted) : fail_at_(fail_at), aborted_(aborted) {}
  void write(Image) override {
    if (frames_ == fail_at_) throw RuntimeError("disk on fire at frame " + std::to_string(frames_));
    ++frames_;
  }
  void finish() override {}
  void abort() noexcept override { *aborted_ = true; }
  std::int64_t frames_written() const override { return frames_; }
  std::string summary() const override { return "failing"; }

 private:
  int fail_at_;
  int frames_ = 0;
  bool* aborted_;
};

TEST(AsyncSink, OutputIsByteIdenticalToADirectEncodeHoweverThreadsInterleave) {
  TempDir dir;
  constexpr int kFrames = 40;
  {
    Mp4Writer direct(dir / "direct.mp4", options());
    for (int k = 0; k < kFrames; ++k) direct.write(moving_disc_frame(kPipelineW, kPipelineH, k));
    direct.finish();
  }
  const std::string expected = toptrace::testing::read_file(dir / "direct.mp4");
  struct Case {
    const char* name;
    std::size_t capacity;
    bool slow_consumer;
    bool slow_producer;
  };
  for (const Case c :
       {Case{"q1-slow-consumer", 1, true, false}, Case{"q8-slow-producer", 8, false, true},
        Case{"q4-both-jitter", 4, true, true}}) {
    const auto path = dir / (std::string(c.name) + ".mp4");
    std::unique_ptr<FrameSink> inner = std::make_unique<Mp4Sink>(path, options());
    if (c.slow_consumer) inner = std::make_unique<JitterSink>(std::move(inner), 7);
    AsyncSink sink(std::move(inner), c.capacity * kPipelineW * kPipelineH * 4);
    std::mt19937 random(11);
    for (int k = 0; k < kFrames; ++k) {
      if (c.slow_producer) std::this_thread::sleep_for(std::chrono::microseconds(random() % 3000));
      sink.write(moving_disc_frame(kPipelineW, kPipelineH, k));
    }
    sink.finish();
    EXPECT_EQ(sink.frames_written(), kFrames) << c.name;
    EXPECT_TRUE(toptrace::testing::read_file(path) == expected)
        << c.name << " differs from the direct encode";
  }
}

TEST(AsyncSink, EncoderThreadErrorReachesTheProducer) {
  bool aborted = false;
  AsyncSink sink(std::make_unique<FailingSink>(3, &aborted), 2 * 4 * 4 * 4);
  std::string message;
  try {
    for (int k = 0; k < 50; ++k) sink.write(Image(4, 4));
    sink.finish();
  } catch (const RuntimeError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "disk on fire at frame 3");
  EXPECT_TRUE(aborted);
  EXPECT_EQ(sink.frames_written(), 3);
  // Still failing on later calls, never silently succeeding.
  EXPECT_THROW(sink.finish(), RuntimeError);
}

// Counts frames, each after a random 0-2 ms (a slow encoder).
class SlowCountingSink final : public FrameSink {
 public:
  void write(Image) override {
    std::this_thread::sleep_for(std::chrono::microseconds(random_() % 2000));
    frames_.fetch_add(1);
  }
  void finish() override {}
  void abort() noexcept override {}
  std::int64_t frames_written() const override { return frames_.load(); }
  std::string summary() const override { return "slow"; }

 private:
  std::mt19937 random_{3};
  std::atomic<std::int64_t> frames_{0};
};

TEST(AsyncSink, QueueIsMeasuredInBytes) {
  const std::size_t frame = kPipelineW * kPipelineH * 4;
  for (const auto& [queue_bytes, most] :
       {std::pair{3 * frame, 3 + 1}, std::pair{frame / 2, 0 + 1}}) {
    // After write() returns at most `queue_bytes` of frames wait, plus the one being written
    // (below one frame's size: none waits, each is handed over to an idle encoder).
    AsyncSink sink(std::make_unique<SlowCountingSink>(), queue_bytes);
    std::int64_t ahead = 0;
    for (int k = 0; k < 40; ++k) {
      sink.write(moving_disc_frame(kPipelineW, kPipelineH, k));
      ahead = std::max(ahead, k + 1 - sink.frames_written());
    }
    sink.finish();
    EXPECT_LE(ahead, most) << queue_bytes << " bytes";
    EXPECT_EQ(sink.frames_written(), 40);
  }
}

TEST(AsyncSink, HandsSpentFramesBackForReuse) {
  TempDir dir;
  AsyncSink sink(std::make_unique<Mp4Sink>(dir / "reuse.mp4", options()));
  int reused = 0;
  for (int k = 0; k < 30; ++k) {
    Image image = sink.take_spent_frame();
    if (!image.rgba.empty()) ++reused;
    image = moving_disc_frame(kPipelineW, kPipelineH, k);  // what rendering into it does
    sink.write(std::move(image));
  }
  sink.finish();
  EXPECT_GT(reused, 0);
  const auto mp4 = testing::decode_mp4(dir / "reuse.mp4");
  ASSERT_EQ(mp4.luma.size(), 30u);
  const auto last = testing::bt709_limited_luma(moving_disc_frame(kPipelineW, kPipelineH, 29));
  EXPECT_GE(testing::psnr(last.data(), mp4.luma.back().data(), last.size(), 1), 35.0);
}

TEST(AsyncSink, AbortLeavesNoMp4AndNoTemporary) {
  TempDir dir;
  {
    AsyncSink sink(std::make_unique<Mp4Sink>(dir / "out.mp4", options()),
                   4 * kPipelineW * kPipelineH * 4);
    for (int k = 0; k < 20; ++k) sink.write(moving_disc_frame(kPipelineW, kPipelineH, k));
    sink.abort();
    EXPECT_TRUE(dir.entries().empty());
  }
  {
    AsyncSink sink(std::make_unique<Mp4Sink>(dir / "out.mp4", options()),
                   4 * kPipelineW * kPipelineH * 4);
    for (int k = 0; k < 20; ++k) sink.write(moving_disc_frame(kPipelineW, kPipelineH, k));
  }  // destroyed without finish()
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AsyncSink, SigintMidStreamFinishesAPlayableMp4WithTheFramesSoFar) {
  TempDir dir;
  const auto path = dir / "interrupted.mp4";
  constexpr int kPlanned = 100, kInterruptAfter = 23;
  std::int64_t kept = 0;
  {
    InterruptGuard guard;
    AsyncSink sink(std::make_unique<Mp4Sink>(path, options()), 4 * kPipelineW * kPipelineH * 4);
    for (int k = 0; k < kPlanned; ++k) {
      if (interrupted()) break;  // what the animation loop does per frame
      sink.write(moving_disc_frame(kPipelineW, kPipelineH, k));
      if (k + 1 == kInterruptAfter) ::raise(SIGINT);
    }
    EXPECT_TRUE(interrupted());
    EXPECT_STREQ(interrupt_signal_name(), "SIGINT");
    sink.finish();
    kept = sink.frames_written();
    EXPECT_NE(sink.summary().find("23 frames, 0.920 s at 25/1 fps"), std::string::npos)
        << sink.summary();
  }
  EXPECT_EQ(kept, kInterruptAfter);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"interrupted.mp4"});
  const auto mp4 = testing::decode_mp4(path);
  EXPECT_EQ(mp4.codec, "h264");
  EXPECT_EQ(mp4.luma.size(), static_cast<std::size_t>(kInterruptAfter));
  EXPECT_EQ(mp4.stream_duration * mp4.stream_tb_num * 25,
            kInterruptAfter * static_cast<std::int64_t>(mp4.stream_tb_den));
  const auto atoms = testing::top_level_atoms(path);
  EXPECT_LT(std::find(atoms.begin(), atoms.end(), "moov"),
            std::find(atoms.begin(), atoms.end(), "mdat"));
  // The last kept frame is frame 22.
  const auto last =
      testing::bt709_limited_luma(moving_disc_frame(kPipelineW, kPipelineH, kInterruptAfter - 1));
  EXPECT_GE(testing::psnr(last.data(), mp4.luma.back().data(), last.size(), 1), 35.0);
}

TEST(PngSequenceSink, WritesNumberedLosslessFrames) {
  TempDir dir;
  const auto folder = dir / "frames";
  PngSequenceSink sink(folder);
  for (int k = 0; k < 3; ++k) sink.write(moving_disc_frame(64, 48, k));
  sink.finish();
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{".toptrace-files", "frame_00000.png",
                                             "frame_00001.png", "frame_00002.png"}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(read_png(folder / PngSequenceSink::frame_name(k)).rgba,
              moving_disc_frame(64, 48, k).rgba);
  }
  EXPECT_EQ(sink.summary(), folder.string() + " (3 frames, frame_00000.png .. frame_00002.png)");
}

TEST(PngSequenceSink, MissingParentFolderIsAnInputError) {
  TempDir dir;
  const auto folder = dir / "missing" / "frames";
  try {
    PngSequenceSink sink(folder);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "missing").string() + " does not exist"),
              std::string::npos)
        << e.what();
  }
}

TEST(TeeSink, WritesMp4AndPngsFromTheSameFrames) {
  TempDir dir;
  std::vector<std::unique_ptr<FrameSink>> sinks;
  sinks.push_back(std::make_unique<Mp4Sink>(dir / "both.mp4", options()));
  sinks.push_back(std::make_unique<PngSequenceSink>(dir / "frames"));
  AsyncSink sink(std::make_unique<TeeSink>(std::move(sinks)), 4 * kPipelineW * kPipelineH * 4);
  for (int k = 0; k < 12; ++k) sink.write(moving_disc_frame(kPipelineW, kPipelineH, k));
  sink.finish();
  EXPECT_EQ(testing::decode_mp4(dir / "both.mp4").luma.size(), 12u);
  EXPECT_EQ(read_png(dir / "frames" / "frame_00011.png").rgba,
            moving_disc_frame(kPipelineW, kPipelineH, 11).rgba);
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_00012.png"));
}

}  // namespace
}  // namespace toptrace::media
