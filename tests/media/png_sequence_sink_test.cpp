// PngSequenceSink: frames encoded on several threads come out whole, exact and in order; errors
// reach the caller; an interrupted or failed sequence keeps whole files with no gap.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <random>
#include <string>

#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"
#include "util/file_record.hpp"
#include "util/interrupt.hpp"

namespace toptrace::media {
namespace {

using testing::moving_disc_frame;
using toptrace::testing::TempDir;

constexpr int kSinkW = 160, kSinkH = 120;

// Frame k: noisy (slow to compress) when k % 3 == 0, smooth otherwise, with alpha varying, so
// that on several threads later frames are often encoded before earlier ones.
Image frame(int k) {
  Image image = moving_disc_frame(kSinkW, kSinkH, k);
  if (k % 3 == 0) image = testing::with_unit_noise(image, static_cast<std::uint32_t>(k));
  for (int x = 0; x < kSinkW; ++x) image.pixel(x, k % kSinkH)[3] = static_cast<std::uint8_t>(x + k);
  return image;
}

std::vector<std::string> frame_names(int n) {
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) names.push_back(PngSequenceSink::frame_name(k));
  return names;
}

// A folder's listing: the frames and the record of them (util/file_record.hpp), which sorts first.
std::vector<std::string> with_record(std::vector<std::string> names) {
  names.insert(names.begin(), FileRecord::kFileName);
  return names;
}

// The names moved into a folder (rename() is how every frame arrives), in the order they came.
class RenameLog {
 public:
  explicit RenameLog(const std::filesystem::path& folder)
      : fd_(inotify_init1(IN_NONBLOCK)),
        watch_(inotify_add_watch(fd_, folder.c_str(), IN_MOVED_TO)) {}
  ~RenameLog() { ::close(fd_); }
  RenameLog(const RenameLog&) = delete;
  RenameLog& operator=(const RenameLog&) = delete;
  bool ok() const { return fd_ >= 0 && watch_ >= 0; }

  std::vector<std::string> names() {
    std::vector<std::string> out;
    alignas(inotify_event) std::array<char, 64 * 1024> buffer;
    for (;;) {
      const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        inotify_event event;
        std::memcpy(&event, buffer.data() + at, sizeof event);
        if (event.len > 0) out.emplace_back(buffer.data() + at + sizeof event);
        at += static_cast<ssize_t>(sizeof event + event.len);
      }
    }
    return out;
  }

 private:
  int fd_;
  int watch_;
};

TEST(PngSequenceSink, FramesOnSeveralThreadsArriveInOrderAndExact) {
  TempDir dir;
  const auto folder = dir / "frames";
  std::filesystem::create_directory(folder);
  RenameLog log(folder);
  ASSERT_TRUE(log.ok());
  constexpr int kFrames = 60;
  {
    PngSequenceSink sink(folder, {.threads = 4, .queue_bytes = 16 * kSinkW * kSinkH * 4});
    for (int k = 0; k < kFrames; ++k) sink.write(frame(k));
    sink.finish();
    EXPECT_EQ(sink.frames_written(), kFrames);
  }
  std::vector<std::string> arrived = frame_names(kFrames);  // renamed into place as 0, 1, 2, ...
  arrived.push_back(FileRecord::kFileName);                 // and their record, when all are
  EXPECT_EQ(log.names(), arrived);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frames"});
  EXPECT_EQ(TempDir::entries_of(folder), with_record(frame_names(kFrames)));  // no temporaries left
  for (int k = 0; k < kFrames; ++k) {
    const Image back = read_png(folder / PngSequenceSink::frame_name(k));
    EXPECT_TRUE(back.rgba == frame(k).rgba) << "frame " << k;
  }
}

TEST(PngSequenceSink, FilesDoNotDependOnTheThreadCount) {
  TempDir dir;
  for (const int threads : {1, 3}) {
    PngSequenceSink sink(dir / ("t" + std::to_string(threads)), {.threads = threads});
    for (int k = 0; k < 12; ++k) sink.write(frame(k));
    sink.finish();
  }
  for (int k = 0; k < 12; ++k) {
    const std::string name = PngSequenceSink::frame_name(k);
    const std::vector<std::uint8_t> expected = encode_png(frame(k));
    EXPECT_EQ(toptrace::testing::read_file(dir / "t1" / name),
              std::string(expected.begin(), expected.end()))
        << name;
    EXPECT_EQ(toptrace::testing::read_file(dir / "t3" / name),
              toptrace::testing::read_file(dir / "t1" / name))
        << name;
  }
}

TEST(PngSequenceSink, AcceptsNoMoreThanItsQueueAhead) {
  TempDir dir;
  // Two threads and room for three frames' bytes: after write() returns, at most three frames
  // are accepted but not yet on disk.
  PngSequenceSink sink(dir / "frames", {.threads = 2, .queue_bytes = 3 * kSinkW * kSinkH * 4});
  std::int64_t most_ahead = 0;
  for (int k = 0; k < 40; ++k) {
    sink.write(frame(k));
    most_ahead = std::max(most_ahead, k + 1 - sink.frames_written());
  }
  sink.finish();
  EXPECT_LE(most_ahead, 3);
  EXPECT_EQ(sink.frames_written(), 40);
}

TEST(PngSequenceSink, BorrowedFramesAreCopiedAndSpentBuffersComeBack) {
  TempDir dir;
  PngSequenceSink sink(dir / "frames", {.threads = 2});
  for (int k = 0; k < 20; ++k) {
    Image image = frame(k);
    sink.write_borrowed(image);
    image.rgba.assign(image.rgba.size(), 0);  // the caller's copy is the caller's
    // Whether a buffer is back yet depends on the workers' timing (write_borrowed takes them
    // too); when one is, it is a whole frame's. None is taken after the last frame's write.
    if (k == 19) break;
    const Image buffer = sink.take_spent_frame();
    if (!buffer.rgba.empty()) {
      EXPECT_EQ(buffer.rgba.size(), static_cast<std::size_t>(kSinkW) * kSinkH * 4);
    }
  }
  sink.finish();
  // The last frame's buffer comes back after the last write, and nothing takes buffers after it:
  // after finish() one is there whatever the timing was.
  EXPECT_EQ(sink.take_spent_frame().rgba.size(), static_cast<std::size_t>(kSinkW) * kSinkH * 4);
  for (int k = 0; k < 20; ++k)
    EXPECT_TRUE(read_png(dir / "frames" / PngSequenceSink::frame_name(k)).rgba == frame(k).rgba);
}

TEST(PngSequenceSink, WriteErrorMidSequenceReachesTheCallerAndLeavesNoGap) {
  TempDir dir;
  const auto folder = dir / "frames";
  std::filesystem::create_directories(folder / PngSequenceSink::frame_name(7) / "blocker");
  std::string message;
  std::int64_t written = -1;
  {
    PngSequenceSink sink(folder, {.threads = 3});
    try {
      for (int k = 0; k < 30; ++k) sink.write(frame(k));
      sink.finish();
    } catch (const InputError& e) {  // a folder where frame 7 goes: refused, not replaced
      message = e.what();
    }
    written = sink.frames_written();
    EXPECT_THROW(sink.finish(), std::runtime_error);  // never silently succeeds afterwards
  }
  EXPECT_NE(message.find((folder / PngSequenceSink::frame_name(7)).string()), std::string::npos)
      << message;
  EXPECT_EQ(written, 7);
  std::vector<std::string> expected = with_record(frame_names(8));  // 0..6 and the blocking "7"
  EXPECT_EQ(TempDir::entries_of(folder), expected);  // nothing after it, no temporaries
  for (int k = 0; k < 7; ++k)
    EXPECT_TRUE(read_png(folder / PngSequenceSink::frame_name(k)).rgba == frame(k).rgba);
}

TEST(PngSequenceSink, SigintKeepsWholeFilesOnly) {
  TempDir dir;
  const auto folder = dir / "frames";
  constexpr int kInterruptAfter = 17;
  std::int64_t kept = 0;
  {
    InterruptGuard guard;
    PngSequenceSink sink(folder, {.threads = 2});
    for (int k = 0; k < 100; ++k) {
      if (interrupted()) break;  // what the animation loop does per frame
      sink.write(frame(k));
      if (k + 1 == kInterruptAfter) ::raise(SIGINT);
    }
    sink.finish();
    kept = sink.frames_written();
  }
  EXPECT_EQ(kept, kInterruptAfter);
  EXPECT_EQ(TempDir::entries_of(folder), with_record(frame_names(kInterruptAfter)));
  for (int k = 0; k < kInterruptAfter; ++k)
    EXPECT_TRUE(read_png(folder / PngSequenceSink::frame_name(k)).rgba == frame(k).rgba);
}

TEST(PngSequenceSink, AbortKeepsAGaplessRunOfWholeFiles) {
  TempDir dir;
  const auto folder = dir / "frames";
  std::int64_t kept = 0;
  {
    PngSequenceSink sink(folder, {.threads = 3});
    for (int k = 0; k < 30; ++k) sink.write(frame(k));
    sink.abort();
    kept = sink.frames_written();
    EXPECT_THROW(sink.write(frame(30)), RuntimeError);
  }
  EXPECT_EQ(TempDir::entries_of(folder), with_record(frame_names(static_cast<int>(kept))));
  for (int k = 0; k < kept; ++k)
    EXPECT_TRUE(read_png(folder / PngSequenceSink::frame_name(k)).rgba == frame(k).rgba);
}

}  // namespace
}  // namespace toptrace::media

namespace toptrace::media {
namespace {

// Issue 20: a rerun that writes fewer frames left the old render's last frames in the folder, so
// the sequence on disk was no single render. The record says which frames a sequence wrote;
// the next one removes those beyond its own last, and nothing it did not record.
TEST(PngSequenceSink, ARerunWithFewerFramesRemovesTheStaleFramesItRecorded) {
  TempDir dir;
  const auto folder = dir / "frames";
  {
    PngSequenceSink sink(folder, {.threads = 2});
    for (int k = 0; k < 10; ++k) sink.write(frame(k));
    sink.finish();
  }
  std::ofstream(folder / PngSequenceSink::frame_name(12)) << "the user's";
  {
    PngSequenceSink sink(folder, {.threads = 2});
    for (int k = 0; k < 4; ++k) sink.write(frame(k + 100));
    sink.finish();
  }
  std::vector<std::string> expected = with_record(frame_names(4));
  expected.push_back(PngSequenceSink::frame_name(12));
  EXPECT_EQ(TempDir::entries_of(folder), expected);
  const FileRecord record(folder, folder);
  EXPECT_EQ(std::vector<std::string>(record.names().begin(), record.names().end()), frame_names(4));
}

}  // namespace
}  // namespace toptrace::media
